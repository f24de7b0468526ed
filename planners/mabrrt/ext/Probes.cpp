// The probe toolkit of the axis probes (Probes.h): one straight probe with its creep to the contact, and a probe
// sliding on along a contact's tangent. The breadth-first axis probes are in AxisProbes.cpp.
#include "planners/mabrrt/ext/Probes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <utility>

namespace unbolt::planners::mabrrt {

namespace ob = ompl::base;

namespace {
/// A probe turns at most this far (radians): slerp goes the short way below pi.
constexpr double kMaxProbeTurn = 0.9 * M_PI;
/// A tangent more than this far (radians) from the blocked direction turns back: not a slide.
constexpr double kMaxSlideTurn = 1.4;
}  // namespace

double roomToBounds(const Eigen::VectorXd& x, const Eigen::VectorXd& dir, const Eigen::VectorXd& lo,
                    const Eigen::VectorXd& hi) {
    double reach = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < dir.size(); ++k) {
        if (dir[k] > 0.0) reach = std::min(reach, (hi[k] - x[k]) / dir[k]);
        if (dir[k] < 0.0) reach = std::min(reach, (lo[k] - x[k]) / dir[k]);
    }
    return reach;
}

Probes::Probes(Core& core, std::shared_ptr<const StartTurns> turns)
    : core_(core), p_(core.p), turns_(std::move(turns)) {}

Probes::~Probes() {
    if (slideTest_ != nullptr) core_.si->freeState(slideTest_);
}

double Probes::probe(const Context& ctx, const Motion* from, const Eigen::VectorXd& dir, ob::State* target,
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
        core_.si->copyState(reached, from->state);
        if (contact != nullptr) core_.si->copyState(contact, from->state);
        return 0.0;
    }
    core_.si->copyState(target, from->state);
    pv->set(target, x + reach * dir);
    std::pair<ob::State*, double> last{reached, 0.0};
    const bool clear = ctx.checkMotion(from->state, target, last, &ctx.stats().connectChecks);
    OMPL_DEBUG("%s:   probe motion: %g of %g, %s", core_.name.c_str(), clear ? reach : last.second * reach, reach,
               clear ? "clear" : "blocked");
    if (clear) {
        core_.si->copyState(reached, target);
        if (contact != nullptr) core_.si->copyState(contact, target);
        if (clearOut != nullptr) *clearOut = true;
        return reach;
    }
    double travel = last.second * reach;
    // Refine resolution: probe_refine x L, or probe_refine radians for a rotation-only probe.
    const double res = p_.probeRefine * core_.sceneScaleOrExtent() /
                       (pv->mode() == DisplacementView::Mode::Rotation ? core_.turnRadius() : 1.0);
    const auto tryStep = [&](double step) {  // reached -> reached + step dir; moves reached if free
        core_.si->copyState(target, reached);
        pv->set(target, x + (travel + step) * dir);
        const bool ok = ctx.checkMotion(reached, target, &ctx.stats().refineChecks, &ctx.stats().refineSeconds);
        if (ok) {
            core_.si->copyState(reached, target);
            travel += step;
        }
        return ok;
    };
    // refineFrom < 0: refine always (a slide needs the contact itself), else only a probe that got that far.
    if (res > 0.0 && travel >= refineFrom && (travel > 0.0 || refineFrom < 0.0)) {
        // Creep on to the contact: doubling steps, back to the smallest after each blocked one.
        core_.si->getStateSpace()->interpolate(from->state, target, last.second, reached);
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
        core_.si->copyState(target, from->state);
        pv->set(target, x + reach * dir);
    } else {
        core_.si->getStateSpace()->interpolate(from->state, target, last.second, reached);
    }
    if (contact != nullptr) core_.si->copyState(contact, reached);
    const double back = std::min(backoff, 0.5 * travel);
    core_.si->getStateSpace()->interpolate(from->state, target, (travel - back) / reach, reached);
    return travel - back;
}

bool Probes::shortMotionFree(const Context& ctx, const ob::State* from, const Eigen::VectorXd& dir, double length) {
    if (slideTest_ == nullptr) slideTest_ = core_.si->allocState();
    core_.si->copyState(slideTest_, from);
    ctx.view().set(slideTest_, ctx.view().get(from) + length * dir);
    if (!core_.si->satisfiesBounds(slideTest_)) return false;
    return ctx.checkMotion(from, slideTest_, &ctx.stats().slideChecks, &ctx.stats().slideSeconds);
}

Eigen::VectorXd Probes::sideOfWall(const Context& ctx, const ob::State* contact, const Eigen::VectorXd& d,
                                   double eps) {
    const unsigned int n = ctx.view().dimension();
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
        if (blocked == 0 || blocked == kRing) return u;  // head-on, or wedged: zero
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
    return u;
}

bool Probes::slideDirection(const Context& ctx, const ob::State* contact, const Eigen::VectorXd& d,
                            Eigen::VectorXd* out, Eigen::VectorXd* wallSide) {
    const unsigned int n = ctx.view().dimension();
    if (n < 2) return false;
    double eps = core_.contactLengthInUse();
    if (ctx.view().mode() == DisplacementView::Mode::Rotation) eps /= core_.turnRadius();  // radians
    Eigen::VectorXd u = sideOfWall(ctx, contact, d, eps);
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

Motion* Probes::slideProbe(const Context& ctx, Motion* from, const Eigen::VectorXd& dir0, int tag,
                                   unsigned int slides, double backoff, double refineFrom, double* travel,
                                   Eigen::VectorXd* finalDir, double deferBelow, bool* deferred,
                                   const SlideGain& gains) {
    const DisplacementView* pv = &ctx.view();
    if (deferred != nullptr) *deferred = false;
    ob::State* target = core_.si->allocState();
    ob::State* reached = core_.si->allocState();
    ob::State* contact = core_.si->allocState();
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
            core_.si->copyState(reached, contact);
            pv->set(reached, hit - backoff * wall);
            placed = ctx.checkMotion(node->state, reached);
        }
        if (!placed && t > 0.0) {
            core_.si->copyState(reached, contact);
            pv->set(reached, hit - std::min(backoff, 0.5 * t) * dir);
            placed = clear || backoff == 0.0 || (hit - start).norm() > std::min(backoff, 0.5 * t);
        }
        if (placed) {
            node = core_.tree.add(reached, node, tag);
            if (core_.tree.checkGoal(node)) break;
        }
        if (s > 0 && gains) {
            if (!gains(gainFrom, node)) break;
            gainFrom = node;
        }
        if (!slide) break;
        ++ctx.stats().slides;
        const auto at = [](const Eigen::VectorXd& v, Eigen::Index i) { return i < v.size() ? v[i] : 0.0; };  // 2-D too
        OMPL_DEBUG("%s:   slide %u: leg %g, at (%g %g %g), dir (%g %g %g) -> (%g %g %g)", core_.name.c_str(), s, t,
                   at(hit, 0), at(hit, 1), at(hit, 2), at(dir, 0), at(dir, 1), at(dir, 2), at(next, 0), at(next, 1),
                   at(next, 2));
        dir = next;
    }
    core_.si->freeState(target);
    core_.si->freeState(reached);
    core_.si->freeState(contact);
    *travel = (pv->get(node->state) - x0).norm();
    if (finalDir != nullptr) *finalDir = dir;
    return node;
}

}  // namespace unbolt::planners::mabrrt
