#include "core/ReversedPlanner.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>

namespace unbolt {

namespace ob = ompl::base;

ReversedPlanner::ReversedPlanner(ob::PlannerPtr inner)
    : ob::Planner(inner->getSpaceInformation(), "Reversed" + inner->getName()), inner_(std::move(inner)) {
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
    auto back = std::make_shared<ob::GoalState>(si_);
    back->setState(pdef_->getStartState(0));
    back->setThreshold(goal->getThreshold());
    reversed->setGoal(back);
    inner_->setProblemDefinition(reversed);
    inner_->setup();
}

ob::PlannerStatus ReversedPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    const ob::PlannerStatus status = inner_->solve(ptc);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) return status;
    const auto& solution = inner_->getProblemDefinition()->getSolutionPath();
    auto path = std::make_shared<ompl::geometric::PathGeometric>(*solution->as<ompl::geometric::PathGeometric>());
    path->reverse();
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return status;
}

void ReversedPlanner::clear() {
    ob::Planner::clear();
    inner_->clear();
}

void ReversedPlanner::getPlannerData(ob::PlannerData& data) const { inner_->getPlannerData(data); }

}  // namespace unbolt
