#pragma once
// Motion validation that can never step through a wall, and never clips a corner unseen.
#include <ompl/base/MotionValidator.h>

#include <functional>
#include <memory>

#include "core/CollisionChecker.h"

namespace unbolt {

/// Checks a straight motion (linear in translation, slerp in rotation) by conservative advancement.
/// At each checked pose a bound b on the free travel is computed: for a pure translation the smallest
/// gap / approach-rate over the nearby piece pairs (CollisionChecker::freeTravel), for a rotation the
/// signed distance itself. The next pose is b + tolerance further on (so one tolerance while in tolerated
/// contact, where b = 0) and never more than `maxStep` (<= half the thinnest solid convex piece, so no wall
/// is stepped over). Between checks the depth stays within the tolerance while the part is clear, and
/// within twice the tolerance while it slides in contact. A stop condition (setStop: the planner's
/// termination condition) is polled at every step: a motion cut short by it is reported invalid.
class SceneMotionValidator : public ompl::base::MotionValidator {
public:
    /// `radius`: largest distance of the moving part's points from its rotation centre (SE(3) only).
    SceneMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const CollisionChecker> checker,
                         bool rotation, double maxStep, double radius);

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;

    double maxStep() const { return maxStep_; }
    /// Polled at every step of every motion; when it returns true the motion is cut short (invalid).
    /// Empty: never. Set it to the planner's termination condition while planning, so a long motion on
    /// a big mesh cannot overrun the time limit.
    void setStop(std::function<bool()> stop) { stop_ = std::move(stop); }
    /// Motions cut short by the stop condition since construction.
    std::size_t stoppedMotions() const { return stopped_; }
    /// Largest displacement of any point of the moving part between s1 and s2.
    double displacementBound(const ompl::base::State* s1, const ompl::base::State* s2) const;

private:
    /// Walks from s1 to s2; returns the parameter of the last valid pose (1 when the motion is valid).
    double walk(const ompl::base::State* s1, const ompl::base::State* s2) const;

    std::shared_ptr<const CollisionChecker> checker_;
    bool rotation_;
    double maxStep_;
    double radius_;
    std::function<bool()> stop_;
    mutable std::size_t stopped_{0};
};

}  // namespace unbolt
