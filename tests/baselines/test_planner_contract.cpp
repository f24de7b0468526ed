// The planner contract every registered planner honours (DESIGN.md: OMPL's planner contract).
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>

#include "assets/PegInBore.h"
#include "baselines/PlannerRegistry.h"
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

ob::PlannerPtr make(const std::string& name, const ExtractionProblem& p) {
    ob::PlannerPtr planner = plannerRegistry().create(name, PlannerContext{p.si, p.scale, &p});
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    return planner;
}

// The contract: every segment passes the problem's own motion validator and the path ends in the goal.
// (`unbolt plan` additionally re-checks at a finer step, which a coarse planner may fail.)
void expectValidSolution(const ExtractionProblem& p) {
    auto path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    const auto& states = path->getStates();
    ASSERT_GE(states.size(), 2u);
    EXPECT_EQ(p.poseOf(states.front()).translation.norm(), 0.0);
    for (std::size_t i = 0; i + 1 < states.size(); ++i)
        EXPECT_TRUE(p.si->checkMotion(states[i], states[i + 1])) << "segment " << i;
    EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(states.back()));
}
}  // namespace

class PlannerContract : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannerContract, SolvesClearsAndSolvesAgain) {
    ompl::RNG::setSeed(11);
    ExtractionProblem p = easyProblem();
    ASSERT_EQ(p.startStatus, StartStatus::Valid);
    ob::PlannerPtr planner = make(GetParam(), p);
    ASSERT_EQ(planner->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    expectValidSolution(p);
    ob::PlannerData data(p.si);
    planner->getPlannerData(data);
    EXPECT_GE(data.numVertices(), 2u);

    planner->clear();
    ob::PlannerData cleared(p.si);
    planner->getPlannerData(cleared);
    EXPECT_EQ(cleared.numVertices(), 0u);
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    expectValidSolution(p);
}

TEST_P(PlannerContract, HonoursATinyTimeBudget) {
    ompl::RNG::setSeed(12);
    assets::PegInBoreOptions hard;  // 0.05 mm clearance: not solvable in a millisecond
    ExtractionProblem p = makeProblem(assets::makePegInBore(hard));
    ob::PlannerPtr planner = make(GetParam(), p);
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus st = planner->solve(0.001);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_NE(st, ob::PlannerStatus::EXACT_SOLUTION);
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
    ob::PlannerPtr planner = make(GetParam(), p);
    EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::INVALID_START);
}

INSTANTIATE_TEST_SUITE_P(Registry, PlannerContract, ::testing::ValuesIn(plannerRegistry().names()),
                         [](const auto& info) {
                             std::string n = info.param;
                             for (auto& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });
