#pragma once
// Axis probes with slides, turn probes and pivot slides (an extension of MabRrt; Probes.cpp, AxisProbes.cpp).
//
// Invariant: every node a probe adds is the end of a motion checked from its parent (a straight leg, a slide leg
// along a contact's tangent, a turn, a pivot slide), backed off its contact; a probe never leaves the state
// bounds nor turns 0.9 pi or more in one motion; the probes stop at their budget, their depth or the termination
// condition.
//
// The probe toolkit (probe, slideProbe, probeFrom) is shared: the connect arms, the turn scan and the screw
// walks probe on from where they end.
#include <cstddef>
#include <functional>
#include <memory>
#include <utility>

#include <Eigen/Core>
#include <ompl/base/State.h>

#include "planners/mabrrt/Context.h"
#include "planners/mabrrt/Core.h"
#include "planners/mabrrt/Phase.h"
#include "planners/mabrrt/ext/StartTurns.h"

namespace unbolt::planners::mabrrt {

/// How far from x along dir (not unit) the box [lo, hi] reaches: infinite along no bound.
double roomToBounds(const Eigen::VectorXd& x, const Eigen::VectorXd& dir, const Eigen::VectorXd& lo,
                    const Eigen::VectorXd& hi);

class Probes {
public:
    /// `turns`: the turn scan's findings (read: the tilts' turns go first, the sense that turned further first).
    Probes(Core& core, std::shared_ptr<const StartTurns> turns);
    ~Probes();
    Probes(const Probes&) = delete;
    Probes& operator=(const Probes&) = delete;

    /// Probes in a row from the end of a connect probe, a turn, a pull or a walk: turn (or move), then pull.
    static constexpr unsigned int kEndProbeDepth = 2;

    /// Breadth-first probes from `start` in the translation view: translations along the frame (sliding), in
    /// SE(3) also turns about each translation leg's direction; at most `budget` probes, `depthLimit` in a row.
    void probeFrom(const Context& ctx, Motion* start, std::size_t budget, unsigned int depthLimit);
    /// Straight motion from `from` along unit `dir` (ctx's view) to the translation bounds; the end reached (the
    /// last valid state when blocked) goes to `reached`; returns the distance travelled.
    /// `backoff` (length): a blocked probe's end is moved back by that much (at most half the travel);
    /// `refineFrom`: a blocked probe creeps on to the contact (probe_refine) only if it travelled this far.
    /// `contact` (optional): receives the refined end before the backoff (where the part touches); `clear`
    /// (optional): whether the motion reached the bounds unblocked.
    double probe(const Context& ctx, const Motion* from, const Eigen::VectorXd& dir, ompl::base::State* target,
                 ompl::base::State* reached, double backoff = 0.0, double refineFrom = 0.0,
                 ompl::base::State* contact = nullptr, bool* clear = nullptr);
    /// A probe along `dir` from `from` that slides on along the contact's tangent up to `slides` times; every
    /// leg's end joins the tree (tag). Returns the last node (`from` if none moved), *travel its distance from
    /// `from` (ctx's view), *finalDir the last leg's direction.
    /// `deferBelow` > 0: a first leg blocked before this travel returns at once (`from`, no creep, no slide) and
    /// sets *deferred (the caller slides it later, if still needed).
    /// `gains` (optional): asked after each slide leg whether it gained enough (from where the last one ended,
    /// to the leg's end); the slides stop at the first that did not.
    using SlideGain = std::function<bool(const Motion* from, const Motion* to)>;
    Motion* slideProbe(const Context& ctx, Motion* from, const Eigen::VectorXd& dir, int tag, unsigned int slides,
                       double backoff, double refineFrom, double* travel, Eigen::VectorXd* finalDir = nullptr,
                       double deferBelow = 0.0, bool* deferred = nullptr, const SlideGain& gains = {});

    Core& core() const { return core_; }
    const StartTurns& startTurns() const { return *turns_; }

private:
    /// Tangent at a contact met moving along unit `dir`: short test motions sideways find the side of the
    /// wall (u), then the smallest angle away from it that is free (bisection). False: head-on or wedged.
    /// `wallSide` (optional): receives u, the unit direction into the wall.
    bool slideDirection(const Context& ctx, const ompl::base::State* contact, const Eigen::VectorXd& dir,
                        Eigen::VectorXd* out, Eigen::VectorXd* wallSide = nullptr);
    /// A test motion of `length` from `from` along unit `dir` (ctx's view) is free.
    bool shortMotionFree(const Context& ctx, const ompl::base::State* from, const Eigen::VectorXd& dir, double length);
    /// The tangent's side u (unit, into the wall) at `contact` from short sideways motions of `eps` (3-D: a ring
    /// of 8 bisected at its blocked arc's ends); zero when head-on or wedged.
    Eigen::VectorXd sideOfWall(const Context& ctx, const ompl::base::State* contact, const Eigen::VectorXd& d,
                               double eps);

    Core& core_;
    const ProbeParams& p_;
    std::shared_ptr<const StartTurns> turns_;
    ompl::base::State* slideTest_{nullptr};  // scratch state of shortMotionFree
};

/// The axis probes as a phase: probeFrom(the start, axis_probe_budget, axis_probe_depth); before Alg. 1, or after
/// it with the principal axes as the frame (axis_probe_frame 2).
class AxisProbesPhase : public Phase {
public:
    AxisProbesPhase(std::shared_ptr<Probes> probes, When when) : probes_(std::move(probes)), when_(when) {}
    const char* name() const override { return "axis probes"; }
    When when() const override { return when_; }
    bool run(const Context& ctx) override;

private:
    std::shared_ptr<Probes> probes_;
    When when_;
};

}  // namespace unbolt::planners::mabrrt
