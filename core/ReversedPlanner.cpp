#include "core/ReversedPlanner.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

namespace unbolt {

namespace ob = ompl::base;

ReversedPlanner::ReversedPlanner(ob::PlannerPtr inner, ob::GoalPtr escape)
    : ob::Planner(inner->getSpaceInformation(), "Reversed" + inner->getName()),
      inner_(std::move(inner)),
      escape_(std::move(escape)) {
    specs_ = inner_->getSpecs();
    specs_.approximateSolutions = false;
    // The inner planner's parameters are the ones that matter; they are logged under its own name.
    for (const auto& [name, p] : inner_->params().getParams()) params_.add(p);
}

void ReversedPlanner::setup() {
    ob::Planner::setup();
    const auto* goal = dynamic_cast<const ob::GoalState*>(pdef_->getGoal().get());
    if (!goal || pdef_->getStartStateCount() != 1)
        throw ompl::Exception(getName() + ": needs one start state and a goal state (a goal pose) to reverse");
    auto reversed = std::make_shared<ob::ProblemDefinition>(si_);
    reversed->addStartState(goal->getState());
    if (escape_) {
        reversed->setGoal(escape_);
    } else {
        auto back = std::make_shared<ob::GoalState>(si_);
        back->setState(pdef_->getStartState(0));
        back->setThreshold(goal->getThreshold());
        reversed->setGoal(back);
    }
    inner_->setProblemDefinition(reversed);
    inner_->setup();
}

ob::PlannerStatus ReversedPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    const ob::PlannerStatus status = inner_->solve(ptc);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) return status;
    const auto& solution = inner_->getProblemDefinition()->getSolutionPath();
    auto path = std::make_shared<ompl::geometric::PathGeometric>(*solution->as<ompl::geometric::PathGeometric>());
    if (escape_ && !connect(path->getState(path->getStateCount() - 1), ptc, *path)) return ob::PlannerStatus::TIMEOUT;
    path->reverse();
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return status;
}

bool ReversedPlanner::connect(const ob::State* from, const ob::PlannerTerminationCondition& ptc,
                              ompl::geometric::PathGeometric& path) {
    const ob::State* start = pdef_->getStartState(0);
    if (si_->checkMotion(from, start)) {
        path.append(start);
        return true;
    }
    auto rest = std::make_shared<ob::ProblemDefinition>(si_);
    rest->setStartAndGoalStates(from, start, 0.0);
    ompl::geometric::RRTConnect connector(si_);
    connector.setProblemDefinition(rest);
    connector.setup();
    while (!ptc()) {
        if (connector.solve(ptc) == ob::PlannerStatus::EXACT_SOLUTION) {
            const auto* tail = rest->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            for (std::size_t i = 1; i < tail->getStateCount(); ++i) path.append(tail->getState(i));
            return true;
        }
    }
    return false;
}

void ReversedPlanner::clear() {
    ob::Planner::clear();
    inner_->clear();
}

void ReversedPlanner::getPlannerData(ob::PlannerData& data) const { inner_->getPlannerData(data); }

}  // namespace unbolt
