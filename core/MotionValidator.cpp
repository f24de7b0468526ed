#include "core/MotionValidator.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <cmath>

#include "core/Problem.h"

namespace unbolt {

namespace ob = ompl::base;

SceneMotionValidator::SceneMotionValidator(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const CollisionChecker> checker, bool rotation,
                                           double maxStep, double radius)
    : ob::MotionValidator(si), checker_(std::move(checker)), rotation_(rotation), maxStep_(maxStep), radius_(radius) {}

double SceneMotionValidator::displacementBound(const ob::State* s1, const ob::State* s2) const {
    return displacementBound(poseFromState(s1, rotation_), poseFromState(s2, rotation_));
}

double SceneMotionValidator::displacementBound(const Pose& a, const Pose& b) const {
    return pointTravel(a, b, rotation_ ? radius_ : 0.0);
}

double SceneMotionValidator::walk(const ob::State* s1, const ob::State* s2) const {
    if (!si_->satisfiesBounds(s2)) return 0.0;
    const Pose a = poseFromState(s1, rotation_), b = poseFromState(s2, rotation_);
    const double total = displacementBound(a, b);
    if (!(total > 0)) return checker_->isValid(a) ? 1.0 : 0.0;
    // Per unit of the motion parameter: the translation and the turn (slerp: a constant rate).
    const Eigen::Vector3d velocity = b.translation - a.translation;
    const Eigen::Vector3d angular = rotation_ ? angularVelocity(a, b) : Eigen::Vector3d::Zero();
    const double tol = checker_->penetrationTolerance();
    const double limit = (1.0 - kContactDepthMargin) * tol, blocked = kMinContactAdvance * tol;
    ob::State* test = nullptr;  // allocated at the second step (most motions take one)
    double t = 0.0, lastValid = 0.0;
    Pose pose = a;
    // Search only as far as the next advance can reach (fewer candidate pairs): start at a few
    // tolerances, double while nothing limits the advance, up to maxStep.
    double radius = std::min(maxStep_, 4.0 * tol);
    for (;;) {
        // The planner's time is up: this motion is not proven valid. (Not polled before the first step: the
        // planner has just decided to check this motion, and a step is short.)
        if (t > 0.0 && stop_ && stop_()) {
            ++stopped_;
            break;
        }
        const double travel = checker_->contactTravel(pose, velocity, angular, radius, limit);
        if (travel < 0) break;  // deeper than the tolerance: t is not valid (only at t = 0: s1 itself)
        lastValid = t;
        // Every pose up to reach (point displacement) further on is no deeper than `limit`.
        const double reach = std::min(travel * total, maxStep_);
        // (Also done when what is left is within the depth margin: every pose there is within the tolerance,
        // so a motion re-checked to its own last valid pose is valid despite the rounding of t.)
        if (t + reach / total >= 1.0 || (1.0 - t) * total <= tol - limit) {
            lastValid = 1.0;
            break;
        }
        if (reach < blocked) break;  // a pair would get deeper than the limit within a sliver: blocked here
        radius = reach >= radius ? std::min(maxStep_, 2.0 * radius) : std::min(maxStep_, std::max(4.0 * tol, 2.0 * reach));
        t += reach / total;
        if (test == nullptr) test = si_->allocState();
        si_->getStateSpace()->interpolate(s1, s2, t, test);
        pose = poseFromState(test, rotation_);
    }
    if (test != nullptr) si_->freeState(test);
    return lastValid;
}

bool SceneMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
    const bool ok = walk(s1, s2) >= 1.0;
    if (ok)
        valid_++;
    else
        invalid_++;
    return ok;
}

bool SceneMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& lastValid) const {
    const double t = walk(s1, s2);
    const bool ok = t >= 1.0;
    if (!ok) {
        lastValid.second = t;
        if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
        invalid_++;
    } else {
        valid_++;
    }
    return ok;
}

}  // namespace unbolt
