// The planner contract every registered planner honours (docs/design.md, "The planners": OMPL's planner contract).
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>

#include "assets/PegInBore.h"
#include "registry/PlannerRegistry.h"
#include "tests/baselines/PlannerTestUtil.h"
#include "core/Problem.h"

using namespace unbolt;
namespace ob = ompl::base;

namespace {
// An easy extraction (1 mm clearance, 5 mm bore) that every planner solves in well under a second.
ExtractionProblem easyProblem() {
    assets::PegInBoreOptions o;
    o.clearance = 1.0;
    o.boreLength = 5.0;
    o.boreRadius = 3.0;
    o.segments = 16;
    return makeProblem(assets::makePegInBore(o));
}

}  // namespace

class PlannerContract : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannerContract, SolvesClearsAndSolvesAgain) {
    ompl::RNG::setSeed(11);
    ExtractionProblem p = easyProblem();
    ASSERT_EQ(p.startStatus, StartStatus::Valid);
    ob::PlannerPtr planner = test::makePlanner(GetParam(), p);
    ASSERT_EQ(planner->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    test::expectValidSolution(p);  // unbolt plan also re-checks at a finer step, which a coarse planner may fail
    ob::PlannerData data(p.si);
    planner->getPlannerData(data);
    EXPECT_GE(data.numVertices(), 2u);

    planner->clear();
    ob::PlannerData cleared(p.si);
    planner->getPlannerData(cleared);
    EXPECT_EQ(cleared.numVertices(), 0u);
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    test::expectValidSolution(p);  // unbolt plan also re-checks at a finer step, which a coarse planner may fail
}

TEST_P(PlannerContract, HonoursATinyTimeBudget) {
    ompl::RNG::setSeed(12);
    assets::PegInBoreOptions hard;  // 0.05 mm clearance: not solvable in a millisecond
    ExtractionProblem p = makeProblem(assets::makePegInBore(hard));
    ob::PlannerPtr planner = test::makePlanner(GetParam(), p);
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus st = planner->solve(0.001);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Not solvable in a millisecond by sampling; mabrrt's axis probes may solve it inside the budget, which
    // is fine as long as it is inside the budget.
    if (st == ob::PlannerStatus::EXACT_SOLUTION) {
        EXPECT_LT(seconds, 0.25) << "solved, but long after the budget";  // slack for load and sanitizers
    }
    EXPECT_LT(seconds, 2.0);  // generous: the point is that the termination condition is checked at all
}

TEST_P(PlannerContract, ReportsAnInvalidStart) {
    ompl::RNG::setSeed(13);
    ExtractionProblem p = easyProblem();
    p.pdef->clearStartStates();
    ob::ScopedState<> inWall(p.si);
    Pose pose;
    pose.translation = {2.5, 0, 2.5};  // the peg pushed into the block
    p.setState(inWall.get(), pose);
    ASSERT_FALSE(p.si->isValid(inWall.get()));
    p.pdef->addStartState(inWall);
    ob::PlannerPtr planner = test::makePlanner(GetParam(), p);
    EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::INVALID_START);
}

INSTANTIATE_TEST_SUITE_P(Registry, PlannerContract, ::testing::ValuesIn(plannerRegistry().names()),
                         [](const auto& info) {
                             std::string n = info.param;
                             for (auto& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });
