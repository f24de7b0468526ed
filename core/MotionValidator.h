#pragma once
// Motion validation that can never step through a wall, and never clips a corner unseen.
#include <ompl/base/MotionValidator.h>

#include <memory>

#include "core/CollisionChecker.h"

namespace unbolt {

/// Checks a straight motion (linear in translation, slerp in rotation) by conservative advancement.
/// At each checked pose a bound b on the free travel is computed: for a pure translation the smallest
/// gap / approach-rate over the nearby piece pairs (CollisionChecker::freeTravel), for a rotation the
/// signed distance itself. The next pose is b + tolerance further on (at least kContactAdvance x
/// tolerance while in tolerated contact) and never more than `maxStep` (<= half the thinnest convex
/// piece, so no wall is stepped over). Between checks the depth stays within the tolerance while the
/// part is clear, and within (1 + kContactAdvance) x tolerance while it slides in contact.
class SceneMotionValidator : public ompl::base::MotionValidator {
public:
    /// `radius`: largest distance of the moving part's points from its rotation centre (SE(3) only).
    SceneMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const CollisionChecker> checker,
                         bool rotation, double maxStep, double radius);

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;

    double maxStep() const { return maxStep_; }
    /// Advance while in tolerated contact, as a fraction of the tolerance (progress guarantee).
    static constexpr double kContactAdvance = 0.25;
    /// Largest displacement of any point of the moving part between s1 and s2.
    double displacementBound(const ompl::base::State* s1, const ompl::base::State* s2) const;

private:
    /// Walks from s1 to s2; returns the parameter of the last valid pose (1 when the motion is valid).
    double walk(const ompl::base::State* s1, const ompl::base::State* s2) const;

    std::shared_ptr<const CollisionChecker> checker_;
    bool rotation_;
    double maxStep_;
    double radius_;
};

}  // namespace unbolt
