#pragma once
// A goal pose as an OMPL goal: ompl::base::GoalState (a GoalSampleableRegion), so every planner that takes a
// goal state (RRT's goal bias, RRT-Connect's goal tree, MAB-RRT's goal_bias) plans to it.
#include <ompl/base/goals/GoalState.h>

#include "core/Scene.h"

namespace unbolt {

class PoseGoal : public ompl::base::GoalState {
public:
    /// `goal`: the state of `pose` in si's space; its threshold is `tolerance` (OMPL's distance).
    PoseGoal(const ompl::base::SpaceInformationPtr& si, const ompl::base::State* goal, const GoalPose& pose);
    const GoalPose& goalPose() const { return pose_; }

private:
    GoalPose pose_;
};

}  // namespace unbolt

namespace ompl::base {
class Planner;
}

namespace unbolt {

struct ExtractionProblem;

/// MAB-RRT's and RRT's goal bias when the goal is a pose: OMPL RRT's default share of goal samples.
inline constexpr double kGoalPoseBias = 0.05;

/// Lets a planner take the problem's goal pose: when the goal is a pose and the planner declares "goal_bias" set to
/// 0 (MAB-RRT's default: "disassembled" needs none), sets it to kGoalPoseBias, so a share of its uniform samples are
/// the goal state. Does nothing for the "disassembled" goal or a planner without the parameter.
void takeGoalPose(ompl::base::Planner& planner, const ExtractionProblem& problem);

}  // namespace unbolt
