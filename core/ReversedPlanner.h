#pragma once
// A planner that solves a start-to-goal-state problem backwards: its inner planner grows from the goal state
// toward the start, and the path it finds is reversed. A rigid part's path is valid both ways (validity and
// motion checks are symmetric), so this is the same problem; it lets a planner built to escape a tight spot
// (MAB-RRT from an assembled pose) plan an insertion into it.
#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

namespace unbolt {

class ReversedPlanner : public ompl::base::Planner {
public:
    /// `escape`: when given, the inner planner plans from the goal state to this region instead (e.g. the
    /// "disassembled" goal: the extraction MAB-RRT is built for), and the path goes on from the state it reached
    /// to the start in a straight motion if that is valid, else by RRT-Connect in the time left.
    explicit ReversedPlanner(ompl::base::PlannerPtr inner, ompl::base::GoalPtr escape = nullptr);

    /// The outer problem's goal must be a GoalState (a goal pose); its threshold becomes the inner goal's.
    void setup() override;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;
    const ompl::base::PlannerPtr& inner() const { return inner_; }

private:
    /// The rest of the way from `from` to the start state, appended to `path`; false if not found in time.
    bool connect(const ompl::base::State* from, const ompl::base::PlannerTerminationCondition& ptc,
                 ompl::geometric::PathGeometric& path);

    ompl::base::PlannerPtr inner_;
    ompl::base::GoalPtr escape_;
};

}  // namespace unbolt
