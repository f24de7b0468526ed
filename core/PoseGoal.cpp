#include "core/PoseGoal.h"

#include <ompl/base/Planner.h>

#include <string>

#include "core/Problem.h"

namespace unbolt {

PoseGoal::PoseGoal(const ompl::base::SpaceInformationPtr& si, const ompl::base::State* goal, const GoalPose& pose)
    : ompl::base::GoalState(si), pose_(pose) {
    setState(goal);
    setThreshold(pose.tolerance);
}

void takeGoalPose(ompl::base::Planner& planner, const ExtractionProblem& problem) {
    if (!problem.goalPose || !planner.params().hasParam("goal_bias")) return;
    std::string value;
    if (planner.params().getParam("goal_bias", value) && std::stod(value) == 0.0)
        planner.params().setParam("goal_bias", std::to_string(kGoalPoseBias));
}

}  // namespace unbolt
