#include "core/MotionValidator.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <cmath>
#include <queue>

namespace unbolt {

namespace ob = ompl::base;

SceneMotionValidator::SceneMotionValidator(const ob::SpaceInformationPtr& si, double step, double radius)
    : ob::MotionValidator(si), step_(step), radius_(radius) {}

unsigned int SceneMotionValidator::segmentCount(const ob::State* s1, const ob::State* s2) const {
    double bound = 0.0;
    if (const auto* se3a = dynamic_cast<const ob::SE3StateSpace::StateType*>(s1)) {
        const auto* se3b = static_cast<const ob::SE3StateSpace::StateType*>(s2);
        const double dx = se3a->getX() - se3b->getX(), dy = se3a->getY() - se3b->getY(),
                     dz = se3a->getZ() - se3b->getZ();
        const auto& qa = se3a->rotation();
        const auto& qb = se3b->rotation();
        const double dot = std::min(1.0, std::abs(qa.x * qb.x + qa.y * qb.y + qa.z * qb.z + qa.w * qb.w));
        const double angle = 2.0 * std::acos(dot);  // rotation angle between the two orientations
        bound = std::sqrt(dx * dx + dy * dy + dz * dz) + angle * radius_;
    } else {
        bound = si_->distance(s1, s2);
    }
    return std::max(1u, static_cast<unsigned int>(std::ceil(bound / step_)));
}

bool SceneMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
    if (!si_->isValid(s2)) {
        invalid_++;
        return false;
    }
    const unsigned int n = segmentCount(s1, s2);
    ob::State* test = si_->allocState();
    // Bisection order: the middle first, then the quarter points, ... (finds collisions early).
    std::queue<std::pair<unsigned int, unsigned int>> pending;
    if (n >= 2) pending.emplace(1, n - 1);
    bool ok = true;
    while (ok && !pending.empty()) {
        auto [lo, hi] = pending.front();
        pending.pop();
        const unsigned int mid = (lo + hi) / 2;
        si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(mid) / n, test);
        if (!si_->isValid(test)) ok = false;
        if (lo < mid) pending.emplace(lo, mid - 1);
        if (mid < hi) pending.emplace(mid + 1, hi);
    }
    si_->freeState(test);
    if (ok)
        valid_++;
    else
        invalid_++;
    return ok;
}

bool SceneMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& lastValid) const {
    // Walk forward so the last valid state is the furthest reachable one.
    const unsigned int n = segmentCount(s1, s2);
    ob::State* test = si_->allocState();
    bool ok = true;
    unsigned int i = 1;
    for (; i <= n; ++i) {
        si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / n, test);
        if (!si_->isValid(test)) {
            ok = false;
            break;
        }
    }
    si_->freeState(test);
    if (!ok) {
        lastValid.second = static_cast<double>(i - 1) / n;
        if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        invalid_++;
    } else {
        valid_++;
    }
    return ok;
}

}  // namespace unbolt
