#pragma once
// BK-RRT (Assemble-Them-All's physics baseline): an RRT whose extension is a Bullet simulation.
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

#include "core/Problem.h"
#include "baselines/PhysicsPlanner.h"
#include "sim/SimWorld.h"

namespace unbolt::baselines {

/// Sample a state (goal bias via the goal region), take the nearest tree node, place the part there at rest and
/// apply a force for one simulation frame (frame skip 100 at dt 1e-3); the resting state the frame ends in joins
/// the tree. The force has the default push magnitude (SimWorld::pushForce: pushFraction L of free travel per
/// frame, so millimetres and metres behave the same) and a direction toward the sample ("toward_sample", the
/// default) or uniformly random. In SE(3) a torque toward the sample's orientation is added (pushTorque).
/// Every edge holds the simulated poses recorded along it, so the solution is a path of simulated states whose
/// every segment passes the problem's motion validator. A simulation that blows up ends solve() with CRASH and
/// simulationStatus() says why.
///
/// Parameters (declareParam): "goal_bias" (0.05), "toward_sample" (1), "push_fraction" (0.05 L / frame),
/// "frame_skip" (100), "dt" (1e-3), "blowup_speed" (1e3 L/s), "min_progress" (1e-3 L: shorter frames add no node).
class BkRrt : public PhysicsPlanner {
public:
    BkRrt(const ompl::base::SpaceInformationPtr& si, const ExtractionProblem& problem);
    ~BkRrt() override;

    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    void setGoalBias(double v) { goalBias_ = v; }
    double getGoalBias() const { return goalBias_; }
    void setTowardSample(bool v) { towardSample_ = v; }
    bool getTowardSample() const { return towardSample_; }
    void setMinProgress(double v) { minProgress_ = v; }
    double getMinProgress() const { return minProgress_; }

    std::size_t iterations() const { return iterations_; }

    struct Node;

private:
    void freeMemory();
    std::shared_ptr<ompl::NearestNeighbors<Node*>> nn_;
    std::vector<Node*> nodes_;
    ompl::base::StateSamplerPtr sampler_;
    ompl::RNG rng_;
    double goalBias_ = 0.05;
    bool towardSample_ = true;
    double minProgress_ = 1e-3;
    std::size_t iterations_ = 0;
};

}  // namespace unbolt::baselines
