#pragma once
// Common ground of the physics baselines (BK-RRT, disassembly BFS): the simulation world they push the
// part in, its settings as declared planner parameters, and the simulation status they report.
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>

#include <memory>
#include <string>
#include <vector>

#include "core/Problem.h"
#include "sim/SimWorld.h"

namespace unbolt::baselines {

class PhysicsPlanner : public ompl::base::Planner {
public:
    /// Declares "push_fraction" (0.05 L / frame), "frame_skip" (100), "dt" (1e-3), "blowup_speed" (1e3 L/s).
    PhysicsPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name, const ExtractionProblem& problem);

    void setPushFraction(double v);
    double getPushFraction() const { return simOptions_.pushFraction; }
    void setFrameSkip(int v);
    int getFrameSkip() const { return simOptions_.frameSkip; }
    void setDt(double v);
    double getDt() const { return simOptions_.dt; }
    /// "blowup_speed" (1e3 L/s): a simulated speed beyond it ends the run with CRASH (energy explosion).
    void setBlowupSpeed(double v);
    double getBlowupSpeed() const { return simOptions_.blowupSpeed; }

    /// Simulation steps taken by the last solve().
    std::uint64_t simulationSteps() const { return world_ ? world_->stepCount() - stepsBefore_ : 0; }
    /// "ok" or the reason the last solve() crashed (simulation blew up).
    const std::string& simulationStatus() const { return simStatus_; }

protected:
    /// Adds the path of simulated poses from the tree root to `end` (nodes with `parent` and `segment`:
    /// the poses from the parent, exclusive, to the node, inclusive) as the solution, exact or not.
    template <typename Node>
    void addSegmentPath(const Node* end, bool exact, double distance) {
        std::vector<const Node*> chain;
        for (const Node* n = end; n; n = n->parent) chain.push_back(n);
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        ompl::base::State* s = si_->allocState();
        for (auto it = chain.rbegin(); it != chain.rend(); ++it)
            for (const Pose& p : (*it)->segment) {
                problem_.setState(s, p);
                path->append(s);
            }
        si_->freeState(s);
        pdef_->addSolutionPath(path, !exact, exact ? 0.0 : distance, getName());
    }
    /// The tree of `nodes` (roots are start vertices) into OMPL planner data.
    template <typename Node>
    void treeData(const std::vector<Node*>& nodes, ompl::base::PlannerData& data) const {
        Planner::getPlannerData(data);
        for (const Node* n : nodes) {
            if (!n->parent)
                data.addStartVertex(ompl::base::PlannerDataVertex(n->state));
            else
                data.addEdge(ompl::base::PlannerDataVertex(n->parent->state), ompl::base::PlannerDataVertex(n->state));
        }
    }

    const ExtractionProblem& problem_;
    sim::SimOptions simOptions_;
    std::unique_ptr<sim::SimWorld> world_;  ///< rebuilt lazily after a setting changes
    std::uint64_t stepsBefore_ = 0;
    std::string simStatus_ = "ok";
};

}  // namespace unbolt::baselines
