// The connect arms (ConnectArm.h): a straight probe along +axis / -axis from the arm's head (the end of its last
// probe, first the anchor), sliding along contacts (connect_slides), kept up to the validator's last valid state
// when blocked; blocked at once after its head has moved, it re-anchors there (reanchor, Reanchoring.h).
#include "planners/mabrrt/ext/ConnectArm.h"

#include <utility>

namespace unbolt::planners::mabrrt {

namespace ob = ompl::base;

namespace {
/// A dead connect arm comes back once the principal axis rests on twice the samples it died at, and on at least
/// this many more (a few samples more do not move the axis).
constexpr std::size_t kReviveSamples = 8;
}  // namespace

ConnectArm::ConnectArm(std::shared_ptr<Probes> probes, std::shared_ptr<Reanchoring> reanchoring, int direction)
    : probes_(std::move(probes)), reanchoring_(std::move(reanchoring)), core_(probes_->core()), p_(core_.p),
      direction_(direction) {
    core_.anchorListeners.emplace_back([this](Motion* node) { restartAt(node); });
}

void ConnectArm::clear() {
    head_ = nullptr;
    dead_ = false;
    deadAt_ = 0;
}

void ConnectArm::restartAt(Motion* node) {
    head_ = node;
    dead_ = false;
}

bool ConnectArm::available() {
    if (!dead_) return true;
    const std::size_t n = core_.pca->sampleCount();
    if (n < 2 * deadAt_ || n < deadAt_ + kReviveSamples) return false;
    dead_ = false;
    head_ = core_.anchor;
    return true;
}

double ConnectArm::pull(const Context& ctx, ob::State* target, ob::State* reached, bool* valid) {
    *valid = false;
    if (!available()) return 0.0;
    const int tag = direction_ > 0 ? kConnectPositive : kConnectNegative;
    Motion* from = head_;
    const Eigen::VectorXd a = (direction_ > 0 ? 1.0 : -1.0) * core_.pca->axis();
    const double minProgress = p_.minProgressFraction * core_.rStar;
    Motion* end = nullptr;
    double travel = 0.0;
    if (p_.connectSlides && core_.p.probeSlides > 0 && !core_.rotationInUse())  // slides: translation only
        end = probes_->slideProbe(ctx, from, a, tag, core_.p.probeSlides, core_.probeBackoff(), 0.0, &travel);
    else if (core_.rotationInUse()) {
        DisplacementView local = core_.view;  // rotation vectors about the head's own orientation (> pi in all)
        local.setReference(from->state);
        travel = probes_->probe(ctx.withView(local), from, a, target, reached);
    } else
        travel = probes_->probe(ctx, from, a, target, reached);
    if (travel < minProgress) {
        // Blocked at once. Where the head has moved away from the anchor, the passage may bend here.
        if (reanchoring_ && from != core_.anchor && reanchoring_->at(ctx, from, a)) return 0.0;
        dead_ = true;  // from the anchor it would retrace the same line: wait for a better axis
        deadAt_ = core_.pca->sampleCount();
        return 0.0;
    }
    *valid = true;
    if (end == nullptr) {
        end = core_.tree.add(reached, from, tag);
        core_.tree.checkGoal(end);
    }
    head_ = end;
    if (core_.rotationInUse() && p_.connectEndProbes > 0 && !core_.tree.solved()) {
        ++ctx.stats().endProbes;  // turned (or moved) along the screw: the pull may start here
        probes_->probeFrom(ctx, end, p_.connectEndProbes, Probes::kEndProbeDepth);
    }
    return p_.rewardConnect * travel / core_.sceneScaleUsed;
}

}  // namespace unbolt::planners::mabrrt
