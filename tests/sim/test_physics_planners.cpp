// The physics baselines: BFS and BK-RRT solve the assemblies, and units do not matter.
#include <gtest/gtest.h>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include "assets/PegInBore.h"
#include "assets/Scenarios.h"
#include "baselines/BkRrt.h"
#include "baselines/DisassemblyBfs.h"
#include "registry/PlannerRegistry.h"
#include "tests/baselines/PlannerTestUtil.h"
#include "sim/Replay.h"

using namespace unbolt;
namespace ob = ompl::base;

namespace {
ExtractionProblem peg(double clearance, double unit = 1.0, double boreLength = 10.0) {
    assets::PegInBoreOptions o;
    o.clearance = clearance;
    o.boreLength = boreLength;
    o.unit = unit;
    return makeProblem(assets::makePegInBore(o));
}

std::vector<Pose> solutionPoses(const ExtractionProblem& p) {
    std::vector<Pose> out;
    for (const ob::State* s : p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates())
        out.push_back(p.poseOf(s));
    return out;
}

}  // namespace

TEST(DisassemblyBfs, SolvesAStraightPegInHole) {
    ompl::RNG::setSeed(1);
    ExtractionProblem p = peg(0.05);
    ob::PlannerPtr planner = test::makePlanner("bfs", p);
    ASSERT_EQ(planner->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    test::expectValidSolution(p);
    // The push along the bore axis extracts it: the end is straight above (or below) the start.
    const Pose end = solutionPoses(p).back();
    EXPECT_NEAR(end.translation.x(), 0.0, p.tolerance);
    EXPECT_NEAR(end.translation.y(), 0.0, p.tolerance);
    EXPECT_GT(std::abs(end.translation.z()), 10.0);
}

TEST(DisassemblyBfs, SolvesTheTSlotAlongTheSlotThenOut) {
    ompl::RNG::setSeed(1);
    const assets::Scenario s = assets::makeScenario("t-bolt");
    ExtractionProblem p = makeProblem(s.scene);
    ob::PlannerPtr planner = test::makePlanner("bfs", p);
    ASSERT_EQ(planner->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    test::expectValidSolution(p);
    const auto poses = solutionPoses(p);
    // It left through the open end (+y), not through the lips or the cap.
    EXPECT_GT(poses.back().translation.y(), 50.0);
    for (const Pose& q : poses) EXPECT_LT(std::abs(q.translation.x()), 1.0);
    // And the planned path replays physically.
    const sim::ReplayResult r = sim::replayPath(p, poses);
    EXPECT_TRUE(r.physical) << "err " << r.maxTrackingError << " depth " << r.maxPenetration;
}

TEST(DisassemblyBfs, MillimetresAndMetresGiveTheSameOutcome) {
    ExtractionProblem mm = peg(0.05, 1.0), m = peg(0.05, 0.001);
    ompl::RNG::setSeed(3);
    ob::PlannerPtr a = test::makePlanner("bfs", mm);
    const auto sa = a->solve(60.0);
    ompl::RNG::setSeed(3);
    ob::PlannerPtr b = test::makePlanner("bfs", m);
    const auto sb = b->solve(60.0);
    ASSERT_EQ(sa, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(sb, ob::PlannerStatus::EXACT_SOLUTION);
    const auto* ba = a->as<baselines::DisassemblyBfs>();
    const auto* bb = b->as<baselines::DisassemblyBfs>();
    EXPECT_EQ(ba->pushes(), bb->pushes());
    EXPECT_EQ(ba->nodeCount(), bb->nodeCount());
    const auto pa = solutionPoses(mm), pb = solutionPoses(m);
    ASSERT_EQ(pa.size(), pb.size());
    EXPECT_NEAR((pa.back().translation / mm.scale - pb.back().translation / m.scale).norm(), 0.0, 1e-9);
}

TEST(BkRrt, SolvesThePegInHoleWithinAGenerousLimit) {
    for (std::uint_fast32_t seed : {1u, 2u}) {
        ompl::RNG::setSeed(seed);
        ExtractionProblem p = peg(0.25);
        ob::PlannerPtr planner = test::makePlanner("bk-rrt", p);
        ASSERT_EQ(planner->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
        test::expectValidSolution(p);
        EXPECT_EQ(planner->as<baselines::BkRrt>()->simulationStatus(), "ok");
    }
}

TEST(PhysicsPlanners, BlowUpEndsTheRunWithAStatus) {
    ExtractionProblem p = peg(0.25);
    for (const std::string name : {"bfs", "bk-rrt"}) {
        ob::PlannerPtr planner = test::makePlanner(name, p);
        // An explosion threshold of 1e-6 L/s: the first push "explodes".
        planner->params().setParam("blowup_speed", "1e-6");
        planner->setup();
        p.pdef->clearSolutionPaths();
        EXPECT_EQ(planner->solve(10.0), ob::PlannerStatus::CRASH) << name;
    }
}
