// MabRrt in SE(3) (issue 15): the angular scale search, screw PCA and turn probes on the analytic key and
// bayonet, and that rotation changes nothing in R^3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "AnalyticProblems.h"
#include "MabRrtTestUtil.h"
#include "planners/MabRrt.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace test = unbolt::planners::test;
using unbolt::planners::MabRrtParams;
using namespace unbolt::planners::test::mabrrt;

namespace {

TEST(MabRrt, TurnsTheKeyThenPullsItOut) {
    // Rotation in MAB-RRT: the angular scale search finds w* on the same validity band, the PCA over
    // (translation, rho x rotation vector) and the rotation arm find the turn; no pure translation solves it.
    for (std::uint_fast32_t seed = 1; seed <= 3; ++seed) {
        test::seed(1000 + seed);
        auto p = test::makeKeyInLock();
        auto planner = expectSolves(p, seed, 10.0);
        ASSERT_TRUE(planner->rotationInUse());
        EXPECT_GT(planner->angularRadius(), 0.0);
        EXPECT_LE(planner->angularRadius(), 3.15);
        EXPECT_NEAR(planner->rotationScale(), planner->scaleSearchResult().radius / planner->angularRadius(), 1e-12);
        EXPECT_EQ(planner->axis().size(), 6);
        if (!p.pdef->hasExactSolution()) continue;
        const auto& states = p.pdef->getSolutionPath()->as<og::PathGeometric>()->getStates();
        double turned = 0.0;
        for (const auto* st : states) turned = std::max(turned, std::abs(test::turnAboutZ(st)));
        EXPECT_GT(turned, 0.5) << "seed " << seed;  // the key turned (0.6 rad needed)
        std::printf("key in lock seed %u: %zu iterations, %zu motion checks, w* %.4g rad, rho %.4g\n",
                    static_cast<unsigned>(seed), planner->iterations(), planner->motionChecks(),
                    planner->angularRadius(), planner->rotationScale());
    }
}

TEST(MabRrt, TurnProbesSolveTheBayonet) {
    // Push, turn, pull: a translation probe pushes to the bottom, a turn probe about that leg's direction turns
    // the lugs free, and the probes from there pull out, before any RRT iteration.
    for (std::uint_fast32_t seed = 1; seed <= 3; ++seed) {
        test::seed(1200 + seed);
        auto p = test::makeKeyInLock(0.6, 0.05, 0.02, 10.0, 2.0);
        auto planner = expectSolves(p, seed, 10.0);
        EXPECT_GT(planner->stats().turnProbes, 0u);
        EXPECT_EQ(planner->iterations(), 0u) << "seed " << seed;
        std::printf("bayonet seed %u: %zu probes (%zu turns), %zu motion checks\n", static_cast<unsigned>(seed),
                    planner->stats().axisProbes, planner->stats().turnProbes, planner->motionChecks());
    }
}

TEST(MabRrt, WithoutRotationTheKeyStaysLocked) {
    // rotation off: the arms keep the start's orientation; only the uniform arm turns, and not in time.
    test::seed(1100);
    auto p = test::makeKeyInLock();
    MabRrtParams params;
    params.rotation = false;
    auto planner = makePlanner(p, params);
    planner->solve(ob::PlannerTerminationCondition([&] { return planner->iterations() >= 3000; }));
    EXPECT_FALSE(planner->rotationInUse());
    EXPECT_EQ(planner->axis().size(), 3);
    EXPECT_FALSE(p.pdef->hasExactSolution());
}

TEST(MabRrt, RotationParameterLeavesRnPlanningUnchanged) {
    // In R^3 there is no SO(3): rotation on or off, the same seed grows the same tree.
    for (Builder build : {+[] { return test::makeTiltedBore(0.5); }, +[] { return test::makeLPassage(); }}) {
        std::vector<std::vector<double>> trees;
        for (bool rotation : {false, true}) {
            test::seed(88);
            auto p = build();
            MabRrtParams params = withoutAxisProbes();
            params.rotation = rotation;
            params.rotationArm = rotation;
            auto planner = makePlanner(p, params);
            planner->solve(ob::PlannerTerminationCondition([&] { return planner->iterations() >= 1000; }));
            EXPECT_FALSE(planner->rotationInUse());
            trees.push_back(vertexCoordinates(p, *planner));
        }
        ASSERT_GT(trees[0].size(), 3u);
        EXPECT_EQ(trees[0], trees[1]);
    }
}

}  // namespace
