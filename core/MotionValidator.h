#pragma once
// Motion validation that can never step through a wall, and never clips a corner unseen.
#include <ompl/base/MotionValidator.h>

#include <functional>
#include <memory>

#include "core/CollisionChecker.h"

namespace unbolt {

/// Checks a straight motion (linear in translation, slerp in rotation) by conservative advancement on the
/// convex pieces: at each checked pose CollisionChecker::contactTravel bounds how far the motion can go with no
/// pair deeper than (1 - kContactDepthMargin) x tolerance anywhere on the way (per pair: signed distance plus
/// that limit, over the closing rate along the pair's normal plus spin x the piece's radius), and the walk
/// advances by that bound, at most `maxStep` (<= half the thinnest solid convex piece). So the depth stays
/// within the tolerance at every pose of an accepted motion, not just the checked ones (a path made of accepted
/// motions passes checkPath), and a face sliding on a face (closing rate 0) goes in long steps. When the bound
/// falls below kMinContactAdvance x tolerance the motion is blocked there: the last valid pose is the last one
/// checked. A contact approached along a straight line (the bound exact) is stopped at the depth limit itself,
/// kContactDepthMargin x tolerance / closing rate before the first invalid pose; elsewhere within
/// kMinContactAdvance x tolerance of where the bound reaches the limit. (The floor keeps a turn in contact, whose
/// bound is looser, from creeping at ever smaller steps.)
/// A stop condition (setStop: the planner's termination condition) is polled before every step after the
/// first: a motion cut short by it is reported invalid.
class SceneMotionValidator : public ompl::base::MotionValidator {
public:
    /// Between checks the depth stays below (1 - this) x tolerance: room for the GJK/EPA rounding.
    static constexpr double kContactDepthMargin = 1e-6;
    /// A motion whose next certified advance (point displacement) is shorter than this x tolerance is blocked there.
    static constexpr double kMinContactAdvance = 0.1;

    /// `radius`: largest distance of the moving part's points from its rotation centre (SE(3) only).
    SceneMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const CollisionChecker> checker,
                         bool rotation, double maxStep, double radius);

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;

    double maxStep() const { return maxStep_; }
    const CollisionChecker& checker() const { return *checker_; }
    /// Polled before every step of every motion but its first; when it returns true the motion is cut short
    /// (invalid).
    /// Empty: never. Set it to the planner's termination condition while planning, so a long motion on
    /// a big mesh cannot overrun the time limit.
    void setStop(std::function<bool()> stop) { stop_ = std::move(stop); }
    /// Motions cut short by the stop condition since construction.
    std::size_t stoppedMotions() const { return stopped_; }
    /// Largest displacement of any point of the moving part between s1 and s2.
    double displacementBound(const ompl::base::State* s1, const ompl::base::State* s2) const;

private:
    /// displacementBound on poses already converted from the states.
    double displacementBound(const Pose& a, const Pose& b) const;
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
