#pragma once
// Common ground of the physics baselines (BK-RRT, disassembly BFS): the simulation world they push the
// part in, its settings as declared planner parameters, and the simulation status they report.
#include <ompl/base/Planner.h>

#include <memory>
#include <string>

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
    const ExtractionProblem& problem_;
    sim::SimOptions simOptions_;
    std::unique_ptr<sim::SimWorld> world_;  ///< rebuilt lazily after a setting changes
    std::uint64_t stepsBefore_ = 0;
    std::string simStatus_ = "ok";
};

}  // namespace unbolt::baselines
