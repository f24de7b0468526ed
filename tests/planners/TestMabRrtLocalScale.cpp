// MabRrt's local scale and direction along the tree (local_stall, planners/mabrrt/LocalScale.cpp): where the
// frontier stalls, Alg. 1 and the PCA rerun at a frontier node and two arms sample along the local axis.
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>

#include <cstdio>
#include <memory>

#include "AnalyticProblems.h"
#include "MabRrtTestUtil.h"
#include "planners/MabRrt.h"

namespace {

namespace ob = ompl::base;
namespace test = unbolt::planners::test;
using unbolt::planners::MabRrt;
using unbolt::planners::MabRrtParams;
using namespace unbolt::planners::test::mabrrt;

/// The core and the bandit only: no probes, no connect arms, so the L passage's bend is the loop's to find.
MabRrtParams loopOnly(unsigned int localStall) {
    MabRrtParams params;
    params.axisProbes = false;
    params.connectArms = false;
    params.localStall = localStall;
    return params;
}

struct Outcome {
    bool solved{false};
    std::size_t iterations{0};
    unbolt::planners::mabrrt::LocalScaleStats local;
};

Outcome planL(const MabRrtParams& params, std::size_t iterations, std::uint_fast32_t seed) {
    test::seed(seed);
    auto p = test::makeLPassage(0.5, 20.0, 30.0);
    auto planner = makePlanner(p, params);
    solveIterations(*planner, iterations);
    // Every edge is a motion the validator accepts (the local samples join the tree as checked motions).
    ob::PlannerData data(p.si);
    planner->getPlannerData(data);
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
        std::vector<unsigned int> out;
        data.getEdges(i, out);
        for (unsigned int j : out)
            EXPECT_TRUE(p.si->checkMotion(data.getVertex(i).getState(), data.getVertex(j).getState()));
    }
    return {p.pdef->hasExactSolution(), planner->iterations(), planner->localScaleStats()};
}

TEST(MabRrtLocalScale, TheBendsLocalAxisTakesTheTreeUpTheShaft) {
    constexpr std::size_t kIterations = 6000;
    std::size_t withLocal = 0, without = 0;
    for (std::uint_fast32_t seed = 1; seed <= 3; ++seed) {
        const Outcome on = planL(loopOnly(150), kIterations, 3600 + seed);
        const Outcome off = planL(loopOnly(0), kIterations, 3600 + seed);
        std::printf("seed %u: local on %s in %zu iterations (%zu searches, %zu anchors, %zu/%zu pulls valid); off %s in %zu\n",
                    static_cast<unsigned>(seed), on.solved ? "solved" : "not solved", on.iterations, on.local.searches,
                    on.local.anchors, on.local.valid, on.local.pulls, off.solved ? "solved" : "not solved", off.iterations);
        EXPECT_EQ(off.local.searches, 0u);
        if (on.solved) {
            ++withLocal;
            EXPECT_GT(on.local.anchors, 0u);
            EXPECT_GT(on.local.valid, 0u);
        }
        if (off.solved) ++without;
    }
    EXPECT_EQ(withLocal, 3u);
    EXPECT_GT(withLocal, without);
}

TEST(MabRrtLocalScale, NoSearchBeforeTheFrontierStalls) {
    // In free space the reach grows every few iterations: no local search.
    test::seed(3611);
    auto p = test::makeFreeBox(3);
    auto planner = makePlanner(p, loopOnly(50));
    solveIterations(*planner, 400);
    EXPECT_EQ(planner->localScaleStats().searches, 0u);
    EXPECT_EQ(planner->localScaleStats().pulls, 0u);
}

}  // namespace
