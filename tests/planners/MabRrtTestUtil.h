#pragma once
// Helpers shared by the MabRrt test files (one test binary): build a planner on an analytic problem, solve
// and check the path, the parameters without axis probes, and a tree's vertex coordinates.
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>

#include <memory>
#include <string>
#include <vector>

#include "AnalyticProblems.h"
#include "planners/MabRrt.h"

namespace unbolt::planners::test::mabrrt {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Builder = AnalyticProblem (*)();

inline std::shared_ptr<MabRrt> makePlanner(const AnalyticProblem& p, const MabRrtParams& params = MabRrtParams()) {
    auto planner = std::make_shared<MabRrt>(p.si, params);
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    return planner;
}

// Solves, then checks the path: starts at the start, ends in the goal, every motion valid.
inline std::shared_ptr<MabRrt> expectSolves(const AnalyticProblem& p, std::uint_fast32_t seed, double budget = 10.0,
                                     const MabRrtParams& params = MabRrtParams()) {
    SCOPED_TRACE(p.name + " seed " + std::to_string(seed));
    auto planner = makePlanner(p, params);
    const auto status = planner->solve(budget);
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    if (!p.pdef->hasExactSolution()) {
        ADD_FAILURE() << "not solved";
        return planner;
    }
    auto path = p.pdef->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_GE(path->getStateCount(), 2u);
    EXPECT_TRUE(p.si->equalStates(path->getState(0), p.pdef->getStartState(0)));
    EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(path->getStates().back()));
    for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i)
        EXPECT_TRUE(p.si->checkMotion(path->getState(i), path->getState(i + 1))) << "segment " << i;
    return planner;
}

// mabrrt without its axis probes: what is left when no coordinate axis is the way out.
/// Runs `planner` until it has made `n` iterations (or solved).
inline void solveIterations(MabRrt& planner, std::size_t n) {
    planner.solve(ompl::base::PlannerTerminationCondition([&] { return planner.iterations() >= n; }));
}

inline MabRrtParams withoutAxisProbes(bool reanchor = false) {
    MabRrtParams params;
    params.axisProbes = false;
    params.reanchor = reanchor;
    return params;
}

inline std::vector<double> vertexCoordinates(const AnalyticProblem& p, const MabRrt& planner) {
    ob::PlannerData data(p.si);
    planner.getPlannerData(data);
    std::vector<double> out;
    std::vector<double> reals;
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
        p.si->getStateSpace()->copyToReals(reals, data.getVertex(i).getState());
        out.insert(out.end(), reals.begin(), reals.end());
    }
    return out;
}

}  // namespace unbolt::planners::test::mabrrt
