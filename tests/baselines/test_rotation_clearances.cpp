// mabrrt on the four rotation scenarios at their smallest tested and their largest clearance: each solved within
// a fixed budget of collision queries, with a path that holds and turns the part. A turn no longer than the
// clearance's play once became a probe node of its own (turn_probe_min was an absolute 0.02 rad): at 0.2 mm
// and above, the bayonet's play turns filled the probe budget and the real push-turn-pull was never reached.
#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <string>
#include <tuple>

#include "assets/Scenarios.h"
#include "core/PathQuality.h"
#include "tests/baselines/PlannerTestUtil.h"

using namespace unbolt;
namespace ob = ompl::base;

namespace {
ProblemOptions rotating() {
    ProblemOptions options;
    options.rotation = true;
    return options;
}

/// mabrrt on `p` until solved or 60,000 collision queries.
ob::PlannerStatus solveWithinBudget(ExtractionProblem& p) {
    ob::PlannerPtr planner = test::makePlanner("mabrrt", p);
    const auto* checker = p.checker.get();
    const std::uint64_t from = checker->queryCount();
    return planner->solve(ob::PlannerTerminationCondition([=] { return checker->queryCount() - from >= 60000; }));
}
}  // namespace

class RotationClearance : public ::testing::TestWithParam<std::tuple<std::string, bool>> {};

TEST_P(RotationClearance, MabRrtSolvesWithinABudgetAndTurnsThePart) {
    const auto& [name, widest] = GetParam();
    ompl::RNG::setSeed(21);
    double clearance = 0.05;
    for (const auto& info : assets::builtinScenarios())
        if (info.name == name && widest) clearance = info.maxClearance;
    ExtractionProblem p = makeProblem(assets::makeScenario(name, clearance).scene, rotating());
    ASSERT_EQ(solveWithinBudget(p), ob::PlannerStatus::EXACT_SOLUTION) << name << " at " << clearance << " mm";
    test::expectValidSolution(p);
    double turned = 0.0;
    for (const auto* s : p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates())
        turned = std::max(turned, p.poseOf(s).rotation.angularDistance(Eigen::Quaterniond::Identity()));
    EXPECT_GT(turned, 5.0 * M_PI / 180.0);
}

INSTANTIATE_TEST_SUITE_P(Builtin, RotationClearance,
                         ::testing::Combine(::testing::Values("bayonet", "nut-bolt", "key-lock", "l-bracket"),
                                            ::testing::Bool()),
                         [](const auto& info) {
                             std::string n = std::get<0>(info.param) + (std::get<1>(info.param) ? "_widest" : "_narrow");
                             for (char& ch : n)
                                 if (ch == '-') ch = '_';
                             return n;
                         });

TEST(RotationClearance, TheNutsScrewWalkKeepsOffTheFlanks) {
    // nut-bolt at 0.2 mm: a walk step free where the pitch put it may lie in the tolerance band of a flank (valid,
    // 0.01-0.02 mm into it); the replay's contacts then pushed the nut off and it jammed (tracking error 4.1 mm,
    // seed 1). A free step with a blocked neighbour offset is centred too: 2 of the path's 278 states lie within
    // a quarter clearance of the bolt, 14 of 274 without it (the facet corners' narrow windows stay).
    ompl::RNG::setSeed(21);
    const assets::Scenario scenario = assets::makeScenario("nut-bolt", 0.2);
    ExtractionProblem p = makeProblem(scenario.scene, rotating());
    ASSERT_EQ(solveWithinBudget(p), ob::PlannerStatus::EXACT_SOLUTION);
    std::size_t near = 0, states = 0;
    for (const auto* s : p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates()) {
        if (minimumClearance(p, {p.poseOf(s)}).minimum < 0.25 * scenario.clearance) ++near;
        ++states;
    }
    EXPECT_GT(states, 100u);  // the walk's path, not a shortcut
    EXPECT_LE(near, states / 50) << near << " of " << states << " states within a quarter clearance of the bolt";
}
