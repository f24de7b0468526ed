// Screw walks (ScrewWalks.h). A nut comes off its bolt along a helix whose pitch nobody gives
// the planner: about a candidate axis (the screw axis's turn, the probe directions), each step turns by
// screw_walk_step and moves along the axis by the pitch found so far; a blocked step searches the axial
// offset that is free (screw_walk_search offsets each way, spaced by screw_walk_resolution x r*), and the
// pitch is the walk's rise over its turn. A free step is one motion check; lengths follow r* (scene units).
#include "planners/mabrrt/ext/ScrewWalks.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace unbolt::planners::mabrrt {

namespace ob = ompl::base;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr int kStepHalvings = 2;        // a blocked step is retried with half the turn this many times
constexpr double kSameAxisCos = 1.0 - 1e-9;  // candidate axes closer than this (|cos|) are one axis
constexpr std::size_t kWalksProbedOn = 2;    // the longest walks (both senses of the best axis) are probed on from
}  // namespace

/// One ScrewWalks::walk() call: the walks (both senses about each candidate axis), stepped in turn.
class ScrewWalks::Walker {
public:
    struct Walk {
        Motion* node;
        Eigen::Vector3d axis;  // the turn's axis and sense
        double pitch;          // length per radian along axis (signed), the rise over the turn so far
        double turned{0.0};
        double rise{0.0};
        bool dead{false};
    };

    /// `spacing`: the axial offsets' spacing (the play's scale); 0 = no offset search.
    Walker(Core& core, const Context& ctx, double spacing)
        : core_(core), p_(core.p), ctx_(ctx), s_(spacing), K_(spacing > 0.0 ? p_.screwWalkSearch : 0u),
          turn_(core.si->getStateSpace().get(), DisplacementView::Mode::Rotation), target_(core.si->allocState()) {}
    ~Walker() { core_.si->freeState(target_); }
    Walker(const Walker&) = delete;
    Walker& operator=(const Walker&) = delete;

    /// Walks about `a` both ways from the start, unless a walk about (nearly) that axis exists.
    void addAxis(const Eigen::Vector3d& a, double pitch) {
        if (!(a.norm() > 0.0) || !a.allFinite()) return;
        const Eigen::Vector3d u = a.normalized();
        for (const Walk& w : walks_)
            if (std::abs(w.axis.dot(u)) > kSameAxisCos) return;
        walks_.push_back({core_.tree.root(), u, pitch});
        walks_.push_back({core_.tree.root(), -u, -pitch});
    }
    bool empty() const { return walks_.empty(); }
    std::size_t size() const { return walks_.size(); }

    /// Interleaved, one step each in turn: a wrong axis or sense dies at once or after the play, and the walk
    /// that unscrews does not wait for one that screws in to the bottom first.
    void walk() {
        bool alive = true;
        while (alive && !core_.tree.solved() && !ctx_.stop()) {
            alive = false;
            for (Walk& w : walks_) {
                if (w.dead || core_.tree.solved() || ctx_.stop()) continue;
                step(w);
                // A screw advances: a full turn that did not rise (a free spin) is not one.
                if (w.turned >= p_.screwWalkMaxTurn || (w.turned >= 2.0 * M_PI && std::abs(w.rise) < std::max(s_, 1e-12)))
                    w.dead = true;
                alive = alive || !w.dead;
            }
        }
    }

    /// The walks, longest rise first.
    std::vector<const Walk*> byRise() const {
        std::vector<const Walk*> out;
        for (const Walk& w : walks_) out.push_back(&w);
        std::stable_sort(out.begin(), out.end(),
                         [](const Walk* a, const Walk* b) { return std::abs(a->rise) > std::abs(b->rise); });
        return out;
    }

private:
    /// target = from turned by dtheta about u (about the part's rotation centre) and moved dz along u.
    void place(const Motion* from, const Eigen::Vector3d& u, double dtheta, double dz) {
        core_.si->copyState(target_, from->state);
        turn_.setReference(from->state);
        turn_.set(target_, Eigen::VectorXd(dtheta * u));
        core_.probeView.set(target_, core_.probeView.get(from->state) + dz * Eigen::VectorXd(u));
    }
    bool free(const Motion* from, const Eigen::Vector3d& u, double dtheta, double dz) {
        place(from, u, dtheta, dz);
        return core_.si->satisfiesBounds(target_) && ctx_.checkMotion(from->state, target_);
    }
    /// The state alone (the free interval's ends: the middle is then checked as a motion).
    bool clear(const Motion* from, const Eigen::Vector3d& u, double dtheta, double dz) {
        place(from, u, dtheta, dz);
        if (core_.si->satisfiesBounds(target_)) return ctx_.isValid(target_);
        ++ctx_.stats().scanStates;  // (counted as tested: out of bounds is not clear)
        return false;
    }
    /// The first free offset of a step (0, +s, -s, +2s, -2s, ...) into *off; false if none.
    bool freeOffset(const Walk& w, double dth, double base, double* off) {
        for (unsigned int k = 0; k <= 2 * K_; ++k) {
            const double d = k == 0 ? 0.0 : (k % 2 == 1 ? 1.0 : -1.0) * static_cast<double>((k + 1) / 2) * s_;
            if (free(w.node, w.axis, dth, base + d)) {
                *off = d;
                return true;
            }
        }
        return false;
    }
    /// A step free where the pitch put it may still graze a flank (valid within the tolerance: the walk drifts
    /// into it until a step is blocked): one neighbour offset blocked says it is within s of one. Then the
    /// middle of the free offsets (clear both ways), if that is free.
    double centred(const Walk& w, double dth, double base, double off) {
        const bool centre =
            p_.screwWalkCentre &&
            (off != 0.0 || (K_ > 0 && !(clear(w.node, w.axis, dth, base + s_) && clear(w.node, w.axis, dth, base - s_))));
        if (!centre) return off;
        double lo = off, hi = off;
        for (unsigned int j = 0; j < K_ && clear(w.node, w.axis, dth, base + hi + s_); ++j) hi += s_;
        for (unsigned int j = 0; j < K_ && clear(w.node, w.axis, dth, base + lo - s_); ++j) lo -= s_;
        const double mid = 0.5 * (lo + hi);
        return mid != off && free(w.node, w.axis, dth, base + mid) ? mid : off;
    }
    /// One turn step (halved up to `halvings` times) with the offset search; true if the walk moved on.
    bool turnStep(Walk& w, int halvings) {
        for (int h = 0; h <= halvings; ++h) {
            const double dth = p_.screwWalkStep / static_cast<double>(1 << h);
            const double base = w.pitch * dth;
            double off = 0.0;
            if (!freeOffset(w, dth, base, &off)) continue;
            off = centred(w, dth, base, off);
            place(w.node, w.axis, dth, base + off);
            w.node = core_.tree.add(target_, w.node, kTagAxisProbe);
            w.turned += dth;
            w.rise += base + off;
            w.pitch = w.rise / w.turned;
            ++ctx_.stats().screwSteps;
            core_.tree.checkGoal(w.node);
            return true;
        }
        return false;
    }
    /// At a corner of a faceted thread no turn is free until the part has moved along the axis first: to the
    /// middle of the free offsets along it (a translation), when that is not where it is.
    bool recentre(Walk& w) {
        double lo = 0.0, hi = 0.0;
        for (unsigned int j = 0; j < K_ && free(w.node, w.axis, 0.0, hi + s_); ++j) hi += s_;
        for (unsigned int j = 0; j < K_ && free(w.node, w.axis, 0.0, lo - s_); ++j) lo -= s_;
        const double mid = 0.5 * (lo + hi);
        if (!(std::abs(mid) >= 0.5 * s_)) return false;
        place(w.node, w.axis, 0.0, mid);  // inside the free interval just checked
        w.node = core_.tree.add(target_, w.node, kTagAxisProbe);
        w.rise += mid;
        core_.tree.checkGoal(w.node);
        return true;
    }
    /// A wrong axis is blocked at the first step: it gets one try, without halvings or recentring.
    void step(Walk& w) {
        const bool started = w.turned > 0.0;
        if (turnStep(w, started ? kStepHalvings : 0)) return;
        if (started && recentre(w) && (core_.tree.solved() || turnStep(w, kStepHalvings))) return;
        w.dead = true;
        OMPL_DEBUG("%s: screw walk about (%g %g %g) blocked after %g deg, rise %g (offset spacing %g)",
                   core_.name.c_str(), w.axis[0], w.axis[1], w.axis[2], w.turned * kDegrees, w.rise, s_);
    }

    Core& core_;
    const ScrewParams& p_;
    const Context ctx_;
    double s_;
    unsigned int K_;
    DisplacementView turn_;
    ob::State* target_;
    std::vector<Walk> walks_;
};

ScrewWalks::ScrewWalks(std::shared_ptr<Probes> probes)
    : probes_(std::move(probes)), core_(probes_->core()), p_(core_.p) {}

void ScrewWalks::walk(const Context& ctx, const std::vector<Eigen::Vector3d>& axes, double spacing) {
    if (!p_.screwWalk || !(p_.screwWalkStep > 0.0) || core_.tree.solved() || !core_.rotationPossible ||
        core_.probeView.dimension() != 3)
        return;
    const auto t0 = Clock::now();
    const std::size_t checks0 = ctx.counters().motionChecks;
    // Axial offset spacing, the play's scale: x r* of the translation scale search, or the caller's.
    Walker walker(core_, ctx, axes.empty() ? p_.screwWalkResolution * core_.scaleResult.radius : spacing);
    // Candidate axes: the caller's, else the probe frame's first start_turn_axes directions (the scene's
    // face-normal axes: a bolt's axis is one of them, exactly), then the turn of the screw axis (a few dozen
    // samples' estimate: a walk about it drifts off a tilted axis; its pitch is the first guess) unless it is
    // one of those.
    for (const Eigen::Vector3d& a : axes) walker.addAxis(a, 0.0);
    if (axes.empty()) {
        const Eigen::MatrixXd& frame = core_.frame(core_.probeView.dimension());
        if (frame.rows() == 3)
            for (Eigen::Index c = 0; c < std::min<Eigen::Index>(frame.cols(), core_.p.startTurnAxes); ++c)
                walker.addAxis(frame.col(c), 0.0);
    }
    if (axes.empty() && core_.pca && core_.pca->axis().size() == 6 && core_.view.rotationScale() > 0.0) {
        const Eigen::VectorXd ax = core_.pca->axis();
        const Eigen::Vector3d w = ax.tail(3) / core_.view.rotationScale();  // radians per unit of the axis
        if (ax.tail(3).norm() >= p_.screwProbeMinShare && w.norm() > 0.0)
            walker.addAxis(w, ax.head(3).dot(w.normalized()) / w.norm());
    }
    if (walker.empty()) return;
    walker.walk();
    const auto byRise = walker.byRise();
    ctx.stats().screwPitch = byRise.front()->pitch;
    ctx.stats().screwChecks += ctx.counters().motionChecks - checks0;
    OMPL_INFORM("%s: screw walks: %zu walks, %zu steps, %zu motion checks in %.4f s; longest turned %g deg, rose %g "
                "(pitch %g per deg)",
                core_.name.c_str(), walker.size(), ctx.stats().screwSteps, ctx.counters().motionChecks - checks0,
                since(t0), byRise.front()->turned * kDegrees, byRise.front()->rise, byRise.front()->pitch / kDegrees);
    // Unscrewed but not out: the pull may start where the longest walks ended.
    const double minRise = core_.p.axisProbeMinFraction * core_.sceneScaleOrExtent();
    for (std::size_t i = 0; i < std::min<std::size_t>(kWalksProbedOn, byRise.size()); ++i)
        if (!core_.tree.solved() && !ctx.stop() && std::abs(byRise[i]->rise) >= minRise)
            probes_->probeFrom(ctx, byRise[i]->node, core_.p.connectEndProbes, Probes::kEndProbeDepth);
}

}  // namespace unbolt::planners::mabrrt
