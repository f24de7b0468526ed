#pragma once
// Shared by the planner tests: a registry planner set up on a problem, and the solution check of the
// planner contract (every segment passes the problem's motion validator, the path starts at the
// assembled pose and ends in the goal).
#include <gtest/gtest.h>

#include <ompl/geometric/PathGeometric.h>

#include "registry/PlannerRegistry.h"
#include "core/Problem.h"

namespace unbolt::test {

inline ompl::base::PlannerPtr makePlanner(const std::string& name, const ExtractionProblem& p) {
    ompl::base::PlannerPtr planner = plannerRegistry().create(name, PlannerContext{p.si, p.scale, &p});
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    return planner;
}

inline void expectValidSolution(const ExtractionProblem& p) {
    const auto& states = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates();
    ASSERT_GE(states.size(), 2u);
    EXPECT_EQ(p.poseOf(states.front()).translation.norm(), 0.0);
    for (std::size_t i = 0; i + 1 < states.size(); ++i)
        EXPECT_TRUE(p.si->checkMotion(states[i], states[i + 1])) << "segment " << i;
    EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(states.back()));
}

}  // namespace unbolt::test
