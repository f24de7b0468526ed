#pragma once
// The "disassembled" goal of Assemble-Them-All as an OMPL goal region.
#include <ompl/base/goals/GoalSampleableRegion.h>

#include <functional>
#include <memory>
#include <mutex>

#include "core/Scene.h"

namespace unbolt {

/// Satisfied when the convex hull of the posed moving part does not intersect the convex hull of all
/// fixed parts, and neither part's bounding box contains the other's. Samples goal states by rejection.
class DisassembledGoal : public ompl::base::GoalSampleableRegion {
public:
    using PoseOf = std::function<Pose(const ompl::base::State*)>;
    DisassembledGoal(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene, PoseOf poseOf);
    ~DisassembledGoal() override;

    /// The test on a pose directly.
    bool isDisassembled(const Pose& pose) const;
    bool isSatisfied(const ompl::base::State* st) const override;
    /// OMPL's GoalRegion form (planners call this one): same verdict as isDisassembled().
    bool isSatisfied(const ompl::base::State* st, double* distance) const override;
    /// 0 in the goal, positive outside it.
    double distanceGoal(const ompl::base::State* st) const override;
    /// A lower bound on how far some point of the moving part must move (scene units) before `st` can be
    /// in the goal: the hull penetration depth (signed distance is 1-Lipschitz in displacement); 0 when
    /// the hulls are apart (nested or touching poses are only a test away). `satisfied`, if given, gets
    /// isSatisfied(st) from the same hull evaluation.
    double displacementToGoal(const ompl::base::State* st, bool* satisfied = nullptr) const;
    /// The largest displacement of a moving-part point along the interpolated motion a -> b:
    /// |translation| + angle x movingRadius() (a bound, exact for a pure translation).
    double sweep(const ompl::base::State* a, const ompl::base::State* b) const;
    void sampleGoal(ompl::base::State* st) const override;
    unsigned int maxSampleCount() const override;

    /// Rejection attempts per sampleGoal call before settling for an invalid goal state.
    void setMaxAttempts(unsigned int n) { maxAttempts_ = n; }

    struct Hulls;

private:
    std::shared_ptr<const Scene> scene_;
    PoseOf poseOf_;
    std::unique_ptr<Hulls> hulls_;
    mutable std::mutex samplerMutex_;
    mutable ompl::base::StateSamplerPtr sampler_;
    unsigned int maxAttempts_ = 1000;
};

}  // namespace unbolt
