// MabRrt's straight probes: one probe (with its creep to the contact), sliding along a contact's tangent,
// and the breadth-first axis probes with their turn probes and pivot slides (frame, axis_probe_frame: the given
// directions, which the registry sets to the scene's face-normal axes; world axes; a random frame; or the scale
// search's principal axes).
#include "planners/MabRrt.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/QR>

namespace unbolt::planners {

namespace ob = ompl::base;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr double kHalfPi = 1.5707963267948966;
/// A probe turns at most this far (radians): slerp goes the short way below pi.
constexpr double kMaxProbeTurn = 0.9 * M_PI;
/// An axis probe creeps on to its contact only past this share of axis_probe_min_travel (play inside the
/// clearance is discarded anyway).
constexpr double kRefineFrom = 0.25;
/// A tangent more than this far (radians) from the blocked direction turns back: not a slide.
constexpr double kMaxSlideTurn = 1.4;
/// A pivot slides' end is a node only past this many of the turn scan's angular plays (as its free turns):
/// turn play is not a node.
constexpr double kPivotPlays = 4.0;
/// tilt_turns_first: the start's queue entries. All: as any node; TiltTurns: only the turns about the axes the
/// scan left for later; Rest: the translations and the other turns.
enum class StartPass { All, TiltTurns, Rest };
/// How far from x along dir (not unit) the box [lo, hi] reaches: infinite along no bound.
double roomToBounds(const Eigen::VectorXd& x, const Eigen::VectorXd& dir, const Eigen::VectorXd& lo,
                    const Eigen::VectorXd& hi) {
    double reach = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < dir.size(); ++k) {
        if (dir[k] > 0.0) reach = std::min(reach, (hi[k] - x[k]) / dir[k]);
        if (dir[k] < 0.0) reach = std::min(reach, (lo[k] - x[k]) / dir[k]);
    }
    return reach;
}
}  // namespace

double MabRrt::probe(const Context& ctx, const Motion* from, const Eigen::VectorXd& dir, ob::State* target,
                     ob::State* reached, double backoff, double refineFrom, ob::State* contact, bool* clearOut) {
    const DisplacementView* pv = &ctx.view();
    if (clearOut != nullptr) *clearOut = false;
    const Eigen::VectorXd x = pv->get(from->state);
    double reach = roomToBounds(x, dir, pv->lowerBounds(), pv->upperBounds());
    if (pv->mode() != DisplacementView::Mode::Translation) {  // at most 0.9 pi of turn: slerp goes the short way
        const double turnRate = pv->mode() == DisplacementView::Mode::Rotation
                                    ? dir.norm()
                                    : dir.tail(3).norm() / pv->rotationScale();
        if (turnRate > 0.0) reach = std::min(reach, kMaxProbeTurn / turnRate);
    }
    reach *= 1.0 - 1e-9;  // just inside the bounds
    if (!std::isfinite(reach) || !(reach > 0.0)) {
        si_->copyState(reached, from->state);
        if (contact != nullptr) si_->copyState(contact, from->state);
        return 0.0;
    }
    si_->copyState(target, from->state);
    pv->set(target, x + reach * dir);
    std::pair<ob::State*, double> last{reached, 0.0};
    const bool clear = ctx.checkMotion(from->state, target, last, &counters_.stats.connectChecks);
    OMPL_DEBUG("%s:   probe motion: %g of %g, %s", getName().c_str(), clear ? reach : last.second * reach, reach,
               clear ? "clear" : "blocked");
    if (clear) {
        si_->copyState(reached, target);
        if (contact != nullptr) si_->copyState(contact, target);
        if (clearOut != nullptr) *clearOut = true;
        return reach;
    }
    double travel = last.second * reach;
    // Refine resolution: probe_refine x L, or probe_refine radians for a rotation-only probe.
    const double res = p_.probeRefine * sceneScaleOrExtent() /
                       (pv->mode() == DisplacementView::Mode::Rotation ? turnRadius() : 1.0);
    const auto tryStep = [&](double step) {  // reached -> reached + step dir; moves reached if free
        si_->copyState(target, reached);
        pv->set(target, x + (travel + step) * dir);
        const bool ok = ctx.checkMotion(reached, target, &counters_.stats.refineChecks, &counters_.stats.refineSeconds);
        if (ok) {
            si_->copyState(reached, target);
            travel += step;
        }
        return ok;
    };
    // refineFrom < 0: refine always (a slide needs the contact itself), else only a probe that got that far.
    if (res > 0.0 && travel >= refineFrom && (travel > 0.0 || refineFrom < 0.0)) {
        // Creep on to the contact: doubling steps, back to the smallest after each blocked one.
        si_->getStateSpace()->interpolate(from->state, target, last.second, reached);
        double step = res;
        bool blockedAtRes = false;
        while (travel + step < reach) {
            if (tryStep(step)) {
                step *= 2.0;
            } else if (step > res) {
                step = res;
            } else {
                blockedAtRes = true;
                break;
            }
        }
        // Then bisect the last blocked step (probe_refine_bisections): the contact within res / 2^k.
        double b = res;
        for (unsigned int k = 0; blockedAtRes && k < p_.refineBisections; ++k) {
            b *= 0.5;
            tryStep(b);
        }
        si_->copyState(target, from->state);
        pv->set(target, x + reach * dir);
    } else {
        si_->getStateSpace()->interpolate(from->state, target, last.second, reached);
    }
    if (contact != nullptr) si_->copyState(contact, reached);
    const double back = std::min(backoff, 0.5 * travel);
    si_->getStateSpace()->interpolate(from->state, target, (travel - back) / reach, reached);
    return travel - back;
}

bool MabRrt::shortMotionFree(const Context& ctx, const ob::State* from, const Eigen::VectorXd& dir, double length) {
    if (slideTest_ == nullptr) slideTest_ = si_->allocState();
    si_->copyState(slideTest_, from);
    ctx.view().set(slideTest_, ctx.view().get(from) + length * dir);
    if (!si_->satisfiesBounds(slideTest_)) return false;
    return ctx.checkMotion(from, slideTest_, &counters_.stats.slideChecks, &counters_.stats.slideSeconds);
}

bool MabRrt::slideDirection(const Context& ctx, const ob::State* contact, const Eigen::VectorXd& d,
                            Eigen::VectorXd* out, Eigen::VectorXd* wallSide) {
    const unsigned int n = ctx.view().dimension();
    if (n < 2) return false;
    double eps = contactLengthInUse();
    if (ctx.view().mode() == DisplacementView::Mode::Rotation) eps /= turnRadius();  // radians
    // Sideways test motions (perpendicular to d): the blocked ones point into the wall; u, its side.
    const Eigen::MatrixXd basis = PcaCylinderSampler::orthonormalComplement(d);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    if (n == 3) {
        // 8 directions 45 degrees apart around d, then the two ends of the blocked arc bisected: u its middle.
        constexpr int kRing = 8;
        const double step = 2.0 * M_PI / kRing;
        const auto side = [&](double a) { return Eigen::VectorXd(std::cos(a) * basis.col(0) + std::sin(a) * basis.col(1)); };
        std::array<bool, kRing> blockedAt{};
        int blocked = 0;
        for (int k = 0; k < kRing; ++k) {
            blockedAt[static_cast<std::size_t>(k)] = !shortMotionFree(ctx, contact, side(k * step), eps);
            blocked += blockedAt[static_cast<std::size_t>(k)] ? 1 : 0;
        }
        if (blocked == 0 || blocked == kRing) return false;  // head-on, or wedged
        int rises = 0, up = 0, down = 0;  // up: free -> blocked at k -> k + 1; down: blocked -> free
        for (int k = 0; k < kRing; ++k) {
            const bool a = blockedAt[static_cast<std::size_t>(k)], b = blockedAt[static_cast<std::size_t>((k + 1) % kRing)];
            if (!a && b) {
                up = k;
                ++rises;
            }
            if (a && !b) down = k;
        }
        if (rises != 1) {  // several blocked arcs: their directions summed
            for (int k = 0; k < kRing; ++k)
                if (blockedAt[static_cast<std::size_t>(k)]) u += side(k * step);
        } else {
            double fa = up * step, ba = (up + 1) * step;  // free, blocked
            double bb = down * step, fb = (down + 1) * step;  // blocked, free
            for (unsigned int i = 0; i < p_.slideBisections / 2 + 1; ++i) {
                const double m1 = 0.5 * (fa + ba);
                (shortMotionFree(ctx, contact, side(m1), eps) ? fa : ba) = m1;
                const double m2 = 0.5 * (bb + fb);
                (shortMotionFree(ctx, contact, side(m2), eps) ? fb : bb) = m2;
            }
            double lo = 0.5 * (fa + ba), hi = 0.5 * (bb + fb);
            if (hi < lo) hi += 2.0 * M_PI;
            u = side(0.5 * (lo + hi));
        }
    } else {
        for (Eigen::Index c = 0; c < basis.cols(); ++c)
            for (const double sgn : {1.0, -1.0})
                if (!shortMotionFree(ctx, contact, sgn * basis.col(c), eps)) u += sgn * basis.col(c);
    }
    if (!(u.norm() > 1e-9)) return false;  // head-on, or symmetric
    u.normalize();
    // v(phi) turns d away from the wall: blocked at phi = 0 (the probe stopped), free past the tangent.
    const auto v = [&](double phi) { return Eigen::VectorXd(std::cos(phi) * d - std::sin(phi) * u); };
    double hi = kMaxSlideTurn, lo = 0.0;
    while (!shortMotionFree(ctx, contact, v(hi), eps)) {
        hi *= 0.5;
        if (hi < 1e-3) return false;
    }
    for (unsigned int k = 0; k < p_.slideBisections; ++k) {
        const double mid = 0.5 * (lo + hi);
        if (shortMotionFree(ctx, contact, v(mid), eps))
            hi = mid;
        else
            lo = mid;
    }
    *out = v(hi).normalized();
    if (wallSide != nullptr) *wallSide = u;
    return true;
}

MabRrt::Motion* MabRrt::slideProbe(const Context& ctx, Motion* from, const Eigen::VectorXd& dir0, int tag,
                                   unsigned int slides, double backoff, double refineFrom, double* travel,
                                   Eigen::VectorXd* finalDir, double deferBelow, bool* deferred,
                                   const SlideGain& gains) {
    const DisplacementView* pv = &ctx.view();
    if (deferred != nullptr) *deferred = false;
    ob::State* target = si_->allocState();
    ob::State* reached = si_->allocState();
    ob::State* contact = si_->allocState();
    const Eigen::VectorXd x0 = pv->get(from->state);
    Eigen::VectorXd dir = dir0;
    Motion* node = from;
    Motion* gainFrom = from;  // `gains` is asked over each slide leg (the first one: with the probe before it)
    for (unsigned int s = 0;; ++s) {
        bool clear = false;
        const bool mayDefer = s == 0 && deferBelow > 0.0 && slides > 0;
        const double t = probe(ctx, node, dir, target, reached, 0.0, mayDefer ? deferBelow : slides > 0 ? -1.0 : refineFrom,
                               contact, &clear);
        if (mayDefer && !clear && t < deferBelow) {  // blocked at once: no creep, no slide now
            if (deferred != nullptr) *deferred = true;
            break;
        }
        const Eigen::VectorXd start = pv->get(node->state), hit = pv->get(contact);
        Eigen::VectorXd next, wall;
        const bool slide = !clear && s < slides && slideDirection(ctx, contact, dir, &next, &wall) &&
                           next.dot(dir0) >= std::cos(kMaxSlideTurn);  // turning back is not a slide
        // The leg's node: off the wall met (backoff along -u, so the next leg does not run along it at the
        // tolerance; that motion is checked), else `backoff` back along the leg (on it, so valid).
        bool placed = false;
        if (slide && backoff > 0.0 && t > 0.0) {
            si_->copyState(reached, contact);
            pv->set(reached, hit - backoff * wall);
            placed = ctx.checkMotion(node->state, reached);
        }
        if (!placed && t > 0.0) {
            si_->copyState(reached, contact);
            pv->set(reached, hit - std::min(backoff, 0.5 * t) * dir);
            placed = clear || backoff == 0.0 || (hit - start).norm() > std::min(backoff, 0.5 * t);
        }
        if (placed) {
            node = addMotion(reached, node, tag);
            if (checkGoal(node)) break;
        }
        if (s > 0 && gains) {
            if (!gains(gainFrom, node)) break;
            gainFrom = node;
        }
        if (!slide) break;
        ++counters_.stats.slides;
        const auto at = [](const Eigen::VectorXd& v, Eigen::Index i) { return i < v.size() ? v[i] : 0.0; };  // 2-D too
        OMPL_DEBUG("%s:   slide %u: leg %g, at (%g %g %g), dir (%g %g %g) -> (%g %g %g)", getName().c_str(), s, t,
                   at(hit, 0), at(hit, 1), at(hit, 2), at(dir, 0), at(dir, 1), at(dir, 2), at(next, 0), at(next, 1),
                   at(next, 2));
        dir = next;
    }
    si_->freeState(target);
    si_->freeState(reached);
    si_->freeState(contact);
    *travel = (pv->get(node->state) - x0).norm();
    if (finalDir != nullptr) *finalDir = dir;
    return node;
}

void MabRrt::setProbeDirections(const std::vector<Eigen::VectorXd>& directions) {
    std::vector<Eigen::VectorXd> kept;
    for (const auto& d : directions)
        if (d.size() > 0 && d.norm() > 0.0 && d.allFinite() && (kept.empty() || d.size() == kept.front().size()))
            kept.push_back(d.normalized());
    givenDirections_.resize(kept.empty() ? 0 : kept.front().size(), static_cast<Eigen::Index>(kept.size()));
    for (std::size_t i = 0; i < kept.size(); ++i) givenDirections_.col(static_cast<Eigen::Index>(i)) = kept[i];
    ext_.frame.resize(0, 0);
}

Eigen::MatrixXd MabRrt::probeFrameMatrix(unsigned int dimension) {
    const auto n = static_cast<Eigen::Index>(dimension);
    if (p_.probeFrame == MabRrtParams::kFrameGiven && givenDirections_.cols() > 0 && givenDirections_.rows() == n)
        return givenDirections_;
    if (p_.probeFrame == MabRrtParams::kFramePca && core_.pca && core_.pca->dimension() == n) return core_.pca->eigenvectors();
    if (p_.probeFrame == MabRrtParams::kFrameWorld) return Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd g(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) g(i, j) = rng_.gaussian01();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
    return qr.householderQ();
}

bool MabRrt::probeAxes(const Context& ctx) {
    probeFrom(ctx, root_, p_.axisProbeBudget, p_.axisProbeDepth);
    return goalMotion_ != nullptr;
}

/// One call of probeFrom: the breadth-first queue of nodes to probe from, and the probes blocked at once whose
/// slides wait (axis_probe_slides_last).
class MabRrt::ProbeRun {
public:
    struct Node {
        Motion* motion;
        int axis;  // frame axis of the probe that ended here, -1 at the start or after a turn
        unsigned int depth;
        Eigen::VectorXd incoming;  // direction of the translation leg that ended here (empty: none)
        Eigen::VectorXd only;      // a turn stop: probe only along +-this (the turn's axis), else every axis
        StartPass pass{StartPass::All};  // tilt_turns_first: the start in two entries
    };

    ProbeRun(MabRrt& planner, const Context& ctx, Motion* start, std::size_t budget, unsigned int depthLimit)
        : m_(planner), ctx_(ctx), budget_(budget), depthLimit_(depthLimit), probes0_(ctx.stats().axisProbes) {
        const auto& p = m_.p_;
        n_ = ctx_.view().dimension();
        minTravel_ = p.axisProbeMinFraction * m_.sceneScaleOrExtent();
        // A turn is a new node only past turn_probe_min and past the angle that moves the part by
        // axis_probe_min_travel (turn play inside a wide clearance, like translation play, does not branch).
        minTurn_ = std::max(p.turnProbeMin, minTravel_ / m_.turnRadius());
        if (m_.ext_.frame.size() == 0) m_.ext_.frame = m_.probeFrameMatrix(n_);
        turns_ = p.turnProbes && m_.rotationPossible_ && n_ == 3;
        slidesLast_ = p.slidesLast && p.probeSlides > 0;
        queue_.push_back({start, -1, 0, Eigen::VectorXd(), Eigen::VectorXd()});
        // tilt_turns_first: from the start, the turns the scan left for later (ext_.scanTilts) go before the
        // translations.
        if (p.tiltTurnsFirst && turns_ && start == m_.root_ && !m_.ext_.scanTilts.empty() && depthLimit > 1) {
            queue_.front().pass = StartPass::Rest;
            queue_.insert(queue_.begin(), Node{start, -1, 0, Eigen::VectorXd(), Eigen::VectorXd(), StartPass::TiltTurns});
        }
        target_ = m_.si_->allocState();
        reached_ = m_.si_->allocState();
    }
    ~ProbeRun() {
        m_.si_->freeState(target_);
        m_.si_->freeState(reached_);
    }
    ProbeRun(const ProbeRun&) = delete;
    ProbeRun& operator=(const ProbeRun&) = delete;

    void run() {
        for (std::size_t q = 0; m_.goalMotion_ == nullptr && !ctx_.stop(); ++q) {
            while (q >= queue_.size() || spent()) {  // no straight probe left (or none allowed): a deferred one slides
                if (nextDeferred_ >= deferred_.size()) return;  // (it was counted in the budget when deferred)
                const auto item = deferred_[nextDeferred_++];
                probeAlong(item.first, item.second, false);
                if (m_.goalMotion_ != nullptr || ctx_.stop()) return;
            }
            probeNode(q);
        }
    }

private:
    bool spent() const { return ctx_.stats().axisProbes - probes0_ >= budget_ || ctx_.stop(); }
    bool isTilt(Eigen::Index c) const {
        return std::find(m_.ext_.scanTilts.begin(), m_.ext_.scanTilts.end(), c) != m_.ext_.scanTilts.end();
    }
    Eigen::Index axesOf(const Node& node) const { return node.only.size() == n_ ? 1 : m_.ext_.frame.cols(); }

    /// The translation probes from queue entry q, then its turn probes.
    void probeNode(std::size_t q) {
        const Node node = queue_[q];
        const Eigen::Index axes = axesOf(node);
        for (Eigen::Index k = 0; k < 2 * axes && m_.goalMotion_ == nullptr && node.pass != StartPass::TiltTurns; ++k) {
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
        const auto& p = m_.p_;
        const Eigen::Index axes = axesOf(node);
        const int axis = static_cast<int>(k / 2);
        const Eigen::VectorXd dir =
            (k % 2 == 0 ? 1.0 : -1.0) * (axes == 1 ? node.only : Eigen::VectorXd(m_.ext_.frame.col(axis)));
        Motion* m = nullptr;
        double travel = 0.0;
        Eigen::VectorXd last = dir;
        bool wait = false;
        if (p.probeSlides == 0) {
            // Play inside the clearance is discarded anyway: only a probe that got somewhere is refined.
            travel = m_.probe(ctx_, node.motion, dir, target_, reached_, m_.probeBackoff(), kRefineFrom * minTravel_);
            if (travel >= minTravel_) {
                m = m_.addMotion(reached_, node.motion, kTagAxisProbe);
                m_.checkGoal(m);
            }
        } else {
            m = m_.slideProbe(ctx_, node.motion, dir, kTagAxisProbe, p.probeSlides, m_.probeBackoff(),
                              kRefineFrom * minTravel_, &travel, &last, mayDefer ? minTravel_ : 0.0, &wait);
        }
        if (wait) {
            deferred_.emplace_back(node, k);
            ++ctx_.stats().deferredProbes;
        }
        OMPL_DEBUG("%s: axis probe %zu: depth %u, axis %d%c, travel %g%s", m_.getName().c_str(),
                   ctx_.stats().axisProbes, node.depth, axis, k % 2 == 0 ? '+' : '-', travel,
                   wait ? " (blocked at once: slides later)" : mayDefer ? "" : " (slid)");
        if (travel < minTravel_ || m == nullptr) return;
        if (node.depth + 1 < depthLimit_)
            queue_.push_back({m, axes == 1 ? -1 : axis, node.depth + 1, last, Eigen::VectorXd()});
    }

    /// axis_probe_nearer_first: direction index k (even +axis, odd -axis) swapped with its pair when the other
    /// sense has less room to the state bounds from the node (the nearer side of the assembly is probed first).
    Eigen::Index nearerFirst(const Node& node, Eigen::Index k) const {
        if (!m_.p_.nearerFirst) return k;
        const DisplacementView& v = ctx_.view();
        const Eigen::VectorXd dir = node.only.size() == n_ ? node.only : Eigen::VectorXd(m_.ext_.frame.col(k / 2));
        const Eigen::VectorXd x = v.get(node.motion->state);
        const Eigen::VectorXd lo = v.lowerBounds(), hi = v.upperBounds();
        return roomToBounds(x, -dir, lo, hi) < roomToBounds(x, dir, lo, hi) ? (k ^ 1) : k;
    }

    /// Turn probes (SE(3)): about the axis just travelled along, both ways (push, turn, pull); from the start,
    /// about the first start_turn_axes given directions (a key, a lug: nothing to travel along first).
    void turnProbes(const Node& node, std::size_t q) {
        const auto& p = m_.p_;
        std::vector<Eigen::VectorXd> turnAxes;
        std::vector<Eigen::Index> startIndex;  // the last turnAxes: the start's, their given directions' indices
        if (turns_ && node.incoming.size() == 3 && node.depth + 1 < depthLimit_) turnAxes.push_back(node.incoming);
        if (turns_ && node.depth == 0 && m_.ext_.frame.rows() == 3 && p.probeFrame == MabRrtParams::kFrameGiven &&
            m_.givenDirections_.cols() > 0 && depthLimit_ > 1)
            for (Eigen::Index c = 0; c < std::min<Eigen::Index>(m_.ext_.frame.cols(), p.startTurnAxes); ++c)
                if (node.pass == StartPass::All || (node.pass == StartPass::TiltTurns) == isTilt(c)) {
                    turnAxes.push_back(m_.ext_.frame.col(c));
                    startIndex.push_back(c);
                }
        for (std::size_t t = 0; t < turnAxes.size(); ++t) {
            // From the start, the sense the turn scan saw turn further goes first (a bracket tilting one way).
            const std::size_t firstStart = turnAxes.size() - startIndex.size();
            const bool fromStart = node.motion == m_.root_ && t >= firstStart;
            const std::size_t c =
                fromStart ? static_cast<std::size_t>(startIndex[t - firstStart]) : m_.ext_.scanReach.size();
            const bool minusFirst = fromStart && c < m_.ext_.scanReach.size() && m_.ext_.scanReach[c][1] > m_.ext_.scanReach[c][0];
            for (const double sgn : minusFirst ? std::array<double, 2>{-1.0, 1.0} : std::array<double, 2>{1.0, -1.0})
                if (!turnProbe(node, q, turnAxes[t].normalized(), sgn)) return;
        }
    }

    /// The turn probe from `node` about unit `axis` in the sense `sgn` (and its pivot slides and stops); false:
    /// stop probing this node (solved, or the budget is spent).
    bool turnProbe(const Node& node, std::size_t q, const Eigen::VectorXd& axis, double sgn) {
        const Eigen::VectorXd about = sgn * axis;
        const auto& p = m_.p_;
        if (m_.goalMotion_ != nullptr || spent()) return false;
        DisplacementView turnView(m_.si_->getStateSpace().get(), DisplacementView::Mode::Rotation);
        turnView.setReference(node.motion->state);
        ++ctx_.stats().axisProbes;
        ++ctx_.stats().turnProbes;
        double angle = 0.0;  // slides too: the leg's direction is only as exact as its slides
        Motion* m = m_.slideProbe(ctx_.withView(turnView), node.motion, about, kTagAxisProbe, p.probeSlides,
                                  m_.probeBackoff() / m_.turnRadius(), 0.0, &angle);
        Motion* pivoted = pivotSlides(node, m, angle, about, turnView);
        OMPL_DEBUG("%s: turn probe: depth %u, angle %g", m_.getName().c_str(), node.depth, sgn * angle);
        if (m_.goalMotion_ != nullptr) return false;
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
        const auto& p = m_.p_;
        DisplacementView pivotView(m_.si_->getStateSpace().get(), DisplacementView::Mode::Full);
        pivotView.setReference(node.motion->state);
        pivotView.setRotationScale(m_.turnRadius());  // (translation, turn_radius x rotation): point travel
        if (!(p.turnPivotSlides > 0 && pivotView.supported()) || m_.goalMotion_ != nullptr) return nullptr;
        Eigen::VectorXd d = Eigen::VectorXd::Zero(pivotView.dimension());
        d.tail(3) = about;
        Motion* const from = angle < p.turnProbeMin ? node.motion : m;
        const auto gains = [&](const Motion* a, const Motion* b) {
            return turnView.get(b->state).norm() - turnView.get(a->state).norm() >= p.turnProbeMin;
        };
        double travel = 0.0;
        Motion* end = m_.slideProbe(ctx_.withView(pivotView), from, d, kTagAxisProbe, p.turnPivotSlides,
                                    m_.probeBackoff(), 0.0, &travel, nullptr, 0.0, nullptr, gains);
        const double pivotAngle = turnView.get(end->state).norm();
        OMPL_DEBUG("%s: turn probe: pivot slides on to %g", m_.getName().c_str(), pivotAngle);
        if (pivotAngle >= (from == m ? angle : 0.0) + p.turnProbeMin && pivotAngle >= minTurn_ &&
            pivotAngle >= kPivotPlays * m_.ext_.scanPlay)
            return end;
        return nullptr;
    }

    /// A turn that went on freely may have passed the orientation that lets the part out (a key at 90 deg):
    /// stops every turn_probe_stop radians on the way, each probed along the turn's axis, next in the queue
    /// (before the wider search). False: stop probing this node.
    bool turnStops(const Node& node, std::size_t q, const Eigen::VectorXd& axis, double sgn, double angle,
                   const DisplacementView& turnView) {
        const auto& p = m_.p_;
        if (!(p.turnProbeStop > 0.0) || node.depth + 1 >= depthLimit_) return true;
        const Eigen::VectorXd from = turnView.get(node.motion->state);
        std::size_t next = q + 1;
        for (double a = p.turnProbeStop; a < angle - 1e-9; a += p.turnProbeStop) {
            if (spent()) return false;
            m_.si_->copyState(target_, node.motion->state);
            turnView.set(target_, from + a * sgn * axis);
            if (!ctx_.checkMotion(node.motion->state, target_)) break;
            Motion* stop = m_.addMotion(target_, node.motion, kTagAxisProbe);
            m_.checkGoal(stop);
            if (m_.goalMotion_ != nullptr) return false;
            queue_.insert(queue_.begin() + static_cast<std::ptrdiff_t>(next++),
                          Node{stop, -1, node.depth + 1, Eigen::VectorXd(), axis});
        }
        return true;
    }

    MabRrt& m_;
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

void MabRrt::probeFrom(const Context& ctx, Motion* start, std::size_t budget, unsigned int depthLimit) {
    const auto t0 = Clock::now();
    const std::size_t checks0 = counters_.motionChecks;
    {
        ProbeRun run(*this, ctx.withView(probeView_), start, budget, depthLimit);  // translation only, also in SE(3)
        run.run();
    }
    counters_.stats.axisProbeSeconds += since(t0);
    counters_.stats.axisProbeChecks += counters_.motionChecks - checks0;
}

}  // namespace unbolt::planners
