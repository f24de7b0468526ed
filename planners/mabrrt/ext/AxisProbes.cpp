// The axis probes (Probes.h): breadth first from the start (or from where a connect probe, a turn, a pull or a
// screw walk ended) along the probe frame (axis_probe_frame: the given directions, which the registry sets to the
// scene's face-normal axes; world axes; a random frame; or the scale search's principal axes), sliding along
// contacts; in SE(3) with turn probes about each leg's direction, their pivot slides and stops.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <vector>

#include "planners/mabrrt/ext/Probes.h"

namespace unbolt::planners::mabrrt {

namespace ob = ompl::base;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
/// An axis probe creeps on to its contact only past this share of axis_probe_min_travel (play inside the
/// clearance is discarded anyway).
constexpr double kRefineFrom = 0.25;
/// A pivot slides' end is a node only past this many of the turn scan's angular plays (as its free turns):
/// turn play is not a node.
constexpr double kPivotPlays = 4.0;
/// tilt_turns_first: the start's queue entries. All: as any node; TiltTurns: only the turns about the axes the
/// scan left for later; Rest: the translations and the other turns.
enum class StartPass { All, TiltTurns, Rest };

/// One call of Probes::probeFrom: the breadth-first queue of nodes to probe from, and the probes blocked at once whose
/// slides wait (axis_probe_slides_last).
class ProbeRun {
public:
    struct Node {
        Motion* motion;
        int axis;  // frame axis of the probe that ended here, -1 at the start or after a turn
        unsigned int depth;
        Eigen::VectorXd incoming;  // direction of the translation leg that ended here (empty: none)
        Eigen::VectorXd only;      // a turn stop: probe only along +-this (the turn's axis), else every axis
        StartPass pass{StartPass::All};  // tilt_turns_first: the start in two entries
    };

    ProbeRun(Probes& probes, const Context& ctx, Motion* start, std::size_t budget, unsigned int depthLimit)
        : probes_(probes), core_(probes.core()), scan_(probes.startTurns()), ctx_(ctx), budget_(budget), depthLimit_(depthLimit), probes0_(ctx.stats().axisProbes) {
        const auto& p = core_.p;
        n_ = ctx_.view().dimension();
        minTravel_ = p.axisProbeMinFraction * core_.sceneScaleOrExtent();
        // A turn is a new node only past turn_probe_min and past the angle that moves the part by
        // axis_probe_min_travel (turn play inside a wide clearance, like translation play, does not branch).
        minTurn_ = std::max(p.turnProbeMin, minTravel_ / core_.turnRadius());
        core_.frame(n_);  // drawn once after clear()
        turns_ = p.turnProbes && core_.rotationPossible && n_ == 3;
        slidesLast_ = p.slidesLast && p.probeSlides > 0;
        queue_.push_back({start, -1, 0, Eigen::VectorXd(), Eigen::VectorXd()});
        // tilt_turns_first: from the start, the turns the scan left for later (its tilts) go before the
        // translations.
        if (p.tiltTurnsFirst && turns_ && start == core_.tree.root() && !scan_.tilts.empty() && depthLimit > 1) {
            queue_.front().pass = StartPass::Rest;
            queue_.insert(queue_.begin(), Node{start, -1, 0, Eigen::VectorXd(), Eigen::VectorXd(), StartPass::TiltTurns});
        }
        target_ = core_.si->allocState();
        reached_ = core_.si->allocState();
    }
    ~ProbeRun() {
        core_.si->freeState(target_);
        core_.si->freeState(reached_);
    }
    ProbeRun(const ProbeRun&) = delete;
    ProbeRun& operator=(const ProbeRun&) = delete;

    void run() {
        for (std::size_t q = 0; !core_.tree.solved() && !ctx_.stop(); ++q) {
            while (q >= queue_.size() || spent()) {  // no straight probe left (or none allowed): a deferred one slides
                if (nextDeferred_ >= deferred_.size()) return;  // (it was counted in the budget when deferred)
                const auto item = deferred_[nextDeferred_++];
                probeAlong(item.first, item.second, false);
                if (core_.tree.solved() || ctx_.stop()) return;
            }
            probeNode(q);
        }
    }

private:
    bool spent() const { return ctx_.stats().axisProbes - probes0_ >= budget_ || ctx_.stop(); }
    bool isTilt(Eigen::Index c) const {
        return std::find(scan_.tilts.begin(), scan_.tilts.end(), c) != scan_.tilts.end();
    }
    Eigen::Index axesOf(const Node& node) const { return node.only.size() == n_ ? 1 : core_.probeFrame.cols(); }

    /// The translation probes from queue entry q, then its turn probes.
    void probeNode(std::size_t q) {
        const Node node = queue_[q];
        const Eigen::Index axes = axesOf(node);
        for (Eigen::Index k = 0; k < 2 * axes && !core_.tree.solved() && node.pass != StartPass::TiltTurns; ++k) {
            if (static_cast<int>(k / 2) == node.axis) continue;  // along the probe that stopped here: blocked, or back
            if (spent()) return;
            ++ctx_.stats().axisProbes;
            probeAlong(node, nearerFirst(node, k), slidesLast_);
        }
        turnProbes(node, q);
    }

    /// One translation probe from `node` along direction index k (even: +axis, odd: -axis); its end joins the
    /// queue when it got somewhere.
    void probeAlong(const Node& node, Eigen::Index k, bool mayDefer) {
        const auto& p = core_.p;
        const Eigen::Index axes = axesOf(node);
        const int axis = static_cast<int>(k / 2);
        const Eigen::VectorXd dir =
            (k % 2 == 0 ? 1.0 : -1.0) * (axes == 1 ? node.only : Eigen::VectorXd(core_.probeFrame.col(axis)));
        Motion* m = nullptr;
        double travel = 0.0;
        Eigen::VectorXd last = dir;
        bool wait = false;
        if (p.probeSlides == 0) {
            // Play inside the clearance is discarded anyway: only a probe that got somewhere is refined.
            travel = probes_.probe(ctx_, node.motion, dir, target_, reached_, core_.probeBackoff(), kRefineFrom * minTravel_);
            if (travel >= minTravel_) {
                m = core_.tree.add(reached_, node.motion, kTagAxisProbe);
                core_.tree.checkGoal(m);
            }
        } else {
            m = probes_.slideProbe(ctx_, node.motion, dir, kTagAxisProbe, p.probeSlides, core_.probeBackoff(),
                              kRefineFrom * minTravel_, &travel, &last, mayDefer ? minTravel_ : 0.0, &wait);
        }
        if (wait) {
            deferred_.emplace_back(node, k);
            ++ctx_.stats().deferredProbes;
        }
        OMPL_DEBUG("%s: axis probe %zu: depth %u, axis %d%c, travel %g%s", core_.name.c_str(),
                   ctx_.stats().axisProbes, node.depth, axis, k % 2 == 0 ? '+' : '-', travel,
                   wait ? " (blocked at once: slides later)" : mayDefer ? "" : " (slid)");
        if (travel < minTravel_ || m == nullptr) return;
        if (node.depth + 1 < depthLimit_)
            queue_.push_back({m, axes == 1 ? -1 : axis, node.depth + 1, last, Eigen::VectorXd()});
    }

    /// axis_probe_nearer_first: direction index k (even +axis, odd -axis) swapped with its pair when the other
    /// sense has less room to the state bounds from the node (the nearer side of the assembly is probed first).
    Eigen::Index nearerFirst(const Node& node, Eigen::Index k) const {
        if (!core_.p.nearerFirst) return k;
        const DisplacementView& v = ctx_.view();
        const Eigen::VectorXd dir = node.only.size() == n_ ? node.only : Eigen::VectorXd(core_.probeFrame.col(k / 2));
        const Eigen::VectorXd x = v.get(node.motion->state);
        const Eigen::VectorXd lo = v.lowerBounds(), hi = v.upperBounds();
        return roomToBounds(x, -dir, lo, hi) < roomToBounds(x, dir, lo, hi) ? (k ^ 1) : k;
    }

    /// Turn probes (SE(3)): about the axis just travelled along, both ways (push, turn, pull); from the start,
    /// about the first start_turn_axes given directions (a key, a lug: nothing to travel along first).
    void turnProbes(const Node& node, std::size_t q) {
        const auto& p = core_.p;
        std::vector<Eigen::VectorXd> turnAxes;
        std::vector<Eigen::Index> startIndex;  // the last turnAxes: the start's, their given directions' indices
        if (turns_ && node.incoming.size() == 3 && node.depth + 1 < depthLimit_) turnAxes.push_back(node.incoming);
        if (turns_ && node.depth == 0 && core_.probeFrame.rows() == 3 && p.probeFrame == MabRrtParams::kFrameGiven &&
            core_.givenDirections.cols() > 0 && depthLimit_ > 1)
            for (Eigen::Index c = 0; c < std::min<Eigen::Index>(core_.probeFrame.cols(), p.startTurnAxes); ++c)
                if (node.pass == StartPass::All || (node.pass == StartPass::TiltTurns) == isTilt(c)) {
                    turnAxes.push_back(core_.probeFrame.col(c));
                    startIndex.push_back(c);
                }
        for (std::size_t t = 0; t < turnAxes.size(); ++t) {
            // From the start, the sense the turn scan saw turn further goes first (a bracket tilting one way).
            const std::size_t firstStart = turnAxes.size() - startIndex.size();
            const bool fromStart = node.motion == core_.tree.root() && t >= firstStart;
            const std::size_t c =
                fromStart ? static_cast<std::size_t>(startIndex[t - firstStart]) : scan_.reach.size();
            const bool minusFirst = fromStart && c < scan_.reach.size() && scan_.reach[c][1] > scan_.reach[c][0];
            for (const double sgn : minusFirst ? std::array<double, 2>{-1.0, 1.0} : std::array<double, 2>{1.0, -1.0})
                if (!turnProbe(node, q, turnAxes[t].normalized(), sgn)) return;
        }
    }

    /// The turn probe from `node` about unit `axis` in the sense `sgn` (and its pivot slides and stops); false:
    /// stop probing this node (solved, or the budget is spent).
    bool turnProbe(const Node& node, std::size_t q, const Eigen::VectorXd& axis, double sgn) {
        const Eigen::VectorXd about = sgn * axis;
        const auto& p = core_.p;
        if (core_.tree.solved() || spent()) return false;
        DisplacementView turnView(core_.si->getStateSpace().get(), DisplacementView::Mode::Rotation);
        turnView.setReference(node.motion->state);
        ++ctx_.stats().axisProbes;
        ++ctx_.stats().turnProbes;
        double angle = 0.0;  // slides too: the leg's direction is only as exact as its slides
        Motion* m = probes_.slideProbe(ctx_.withView(turnView), node.motion, about, kTagAxisProbe, p.probeSlides,
                                  core_.probeBackoff() / core_.turnRadius(), 0.0, &angle);
        Motion* pivoted = pivotSlides(node, m, angle, about, turnView);
        OMPL_DEBUG("%s: turn probe: depth %u, angle %g deg", core_.name.c_str(), node.depth, sgn * angle * kDegrees);
        if (core_.tree.solved()) return false;
        if (angle >= minTurn_) queue_.push_back({m, -1, node.depth + 1, Eigen::VectorXd(), Eigen::VectorXd()});
        if (pivoted != nullptr) queue_.push_back({pivoted, -1, node.depth + 1, Eigen::VectorXd(), Eigen::VectorXd()});
        if (angle < minTurn_) return true;
        return turnStops(node, q, axis, sgn, angle, turnView);
    }

    /// turn_pivot_slides: a turn stopped about the rotation centre goes on from its end (from the node if it
    /// jammed), one slide at a time in the joint view (it may translate: a pivot elsewhere), while each slide
    /// gains turn_probe_min. Its end (returned when it turned far enough, else null) is probed after the plain
    /// turn's.
    Motion* pivotSlides(const Node& node, Motion* m, double angle, const Eigen::VectorXd& about,
                        const DisplacementView& turnView) {
        const auto& p = core_.p;
        DisplacementView pivotView(core_.si->getStateSpace().get(), DisplacementView::Mode::Full);
        pivotView.setReference(node.motion->state);
        pivotView.setRotationScale(core_.turnRadius());  // (translation, turn_radius x rotation): point travel
        if (!(p.turnPivotSlides > 0 && pivotView.supported()) || core_.tree.solved()) return nullptr;
        Eigen::VectorXd d = Eigen::VectorXd::Zero(pivotView.dimension());
        d.tail(3) = about;
        Motion* const from = angle < p.turnProbeMin ? node.motion : m;
        const auto gains = [&](const Motion* a, const Motion* b) {
            return turnView.get(b->state).norm() - turnView.get(a->state).norm() >= p.turnProbeMin;
        };
        double travel = 0.0;
        Motion* end = probes_.slideProbe(ctx_.withView(pivotView), from, d, kTagAxisProbe, p.turnPivotSlides,
                                    core_.probeBackoff(), 0.0, &travel, nullptr, 0.0, nullptr, gains);
        const double pivotAngle = turnView.get(end->state).norm();
        OMPL_DEBUG("%s: turn probe: pivot slides on to %g deg", core_.name.c_str(), pivotAngle * kDegrees);
        if (pivotAngle >= (from == m ? angle : 0.0) + p.turnProbeMin && pivotAngle >= minTurn_ &&
            pivotAngle >= kPivotPlays * scan_.play)
            return end;
        return nullptr;
    }

    /// A turn that went on freely may have passed the orientation that lets the part out (a key at 90 deg):
    /// stops every turn_probe_stop radians on the way, each probed along the turn's axis, next in the queue
    /// (before the wider search). False: stop probing this node.
    bool turnStops(const Node& node, std::size_t q, const Eigen::VectorXd& axis, double sgn, double angle,
                   const DisplacementView& turnView) {
        const auto& p = core_.p;
        if (!(p.turnProbeStop > 0.0) || node.depth + 1 >= depthLimit_) return true;
        const Eigen::VectorXd from = turnView.get(node.motion->state);
        std::size_t next = q + 1;
        for (double a = p.turnProbeStop; a < angle - 1e-9; a += p.turnProbeStop) {
            if (spent()) return false;
            core_.si->copyState(target_, node.motion->state);
            turnView.set(target_, from + a * sgn * axis);
            if (!ctx_.checkMotion(node.motion->state, target_)) break;
            Motion* stop = core_.tree.add(target_, node.motion, kTagAxisProbe);
            core_.tree.checkGoal(stop);
            if (core_.tree.solved()) return false;
            queue_.insert(queue_.begin() + static_cast<std::ptrdiff_t>(next++),
                          Node{stop, -1, node.depth + 1, Eigen::VectorXd(), axis});
        }
        return true;
    }

    Probes& probes_;
    Core& core_;
    const StartTurns& scan_;  // the turn scan's findings
    const Context ctx_;
    std::size_t budget_;
    unsigned int depthLimit_;
    std::size_t probes0_;
    unsigned int n_{0};
    double minTravel_{0.0}, minTurn_{0.0};
    bool turns_{false}, slidesLast_{false};
    std::vector<Node> queue_;
    std::vector<std::pair<Node, Eigen::Index>> deferred_;
    std::size_t nextDeferred_{0};
    ob::State* target_{nullptr};
    ob::State* reached_{nullptr};
};

}  // namespace

void Probes::probeFrom(const Context& ctx, Motion* start, std::size_t budget, unsigned int depthLimit) {
    const auto t0 = Clock::now();
    const std::size_t checks0 = ctx.counters().motionChecks;
    {
        ProbeRun run(*this, ctx.withView(core_.probeView), start, budget, depthLimit);  // translation only, also in SE(3)
        run.run();
    }
    ctx.stats().axisProbeSeconds += since(t0);
    ctx.stats().axisProbeChecks += ctx.counters().motionChecks - checks0;
}

bool AxisProbesPhase::run(const Context& ctx) {
    Core& core = probes_->core();
    probes_->probeFrom(ctx, core.tree.root(), core.p.axisProbeBudget, core.p.axisProbeDepth);
    return core.tree.solved();
}

}  // namespace unbolt::planners::mabrrt
