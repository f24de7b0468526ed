#pragma once
// A planner that solves a start-to-goal-state problem backwards: its inner planner grows from the goal state
// toward the start, and the path it finds is reversed. A rigid part's path is valid both ways (validity and
// motion checks are symmetric), so this is the same problem; it lets a planner built to escape a tight spot
// (MAB-RRT from an assembled pose) plan an insertion into it.
#include <ompl/base/Planner.h>

namespace unbolt {

class ReversedPlanner : public ompl::base::Planner {
public:
    explicit ReversedPlanner(ompl::base::PlannerPtr inner);

    /// The outer problem's goal must be a GoalState (a goal pose); its threshold becomes the inner goal's.
    void setup() override;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;
    const ompl::base::PlannerPtr& inner() const { return inner_; }

private:
    ompl::base::PlannerPtr inner_;
};

}  // namespace unbolt
