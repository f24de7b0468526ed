// MabRrt's connect arms (arms 3 and 4): a straight probe along +axis / -axis from the arm's head (the end of
// its last probe, first the anchor), sliding along contacts (connect_slides), kept up to the validator's last
// valid state when blocked (RRT-Connect's CONNECT on the escape axis); and re-anchoring (reanchor): a probe
// blocked at once after its head has moved re-anchors axis and cylinders there.
#include "planners/MabRrt.h"

#include <chrono>
#include <memory>
#include <vector>

namespace unbolt::planners {

namespace ob = ompl::base;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
/// A dead connect arm comes back once the principal axis rests on twice the samples it died at, and on at least
/// this many more (a few samples more do not move the axis).
constexpr std::size_t kReviveSamples = 8;
/// A re-anchoring batch is enough once this many samples per dimension point ahead (a forward cap's axis).
constexpr std::size_t kReanchorSamplesPerDimension = 4;
}  // namespace

bool MabRrt::reanchorAt(const Context& ctx, Motion* node, const Eigen::VectorXd& incoming) {
    const auto t0 = Clock::now();
    const Eigen::VectorXd centre = view_.get(node->state);
    const std::size_t wanted = kReanchorSamplesPerDimension * view_.dimension();
    std::vector<Eigen::VectorXd> valid, ahead;
    std::size_t checks = 0;
    for (unsigned int b = 0; b < p_.reanchorBatches && ahead.size() < wanted; ++b) {
        valid.clear();
        core_.search->validityRate(node->state, baseRadius(), &valid, &checks);
        for (const auto& q : valid) {
            const Eigen::VectorXd o = q - centre;
            const double n = o.norm();
            if (n > 0.0 && o.dot(incoming) >= p_.backwardCos * n * incoming.norm()) ahead.push_back(q);
        }
    }
    ctx.counters().motionChecks += checks;
    counters_.stats.growthChecks += checks;
    counters_.stats.reanchorChecks += checks;
    bool moved = false;
    if (!ahead.empty()) {
        auto pca = std::make_unique<PcaCylinderSampler>(view_.dimension());
        pca->setRadiusQuantile(p_.radiusQuantile);
        pca->setIsotropyRatio(p_.isotropyRatio);
        pca->setRadiusFloor(p_.radiusFloor * baseRadius());
        ob::State* tmp = si_->allocState();
        for (const auto& q : ahead) {
            si_->copyState(tmp, node->state);
            view_.set(tmp, q);
            Motion* m = addMotion(tmp, node, kTagReanchor);  // valid motions: tree edges, as the burn-in's
            pca->addSample(q - centre);
            checkGoal(m);
        }
        si_->freeState(tmp);
        pca->recompute();
        core_.pca = std::move(pca);
        core_.anchor = node;
        core_.anchorTranslation = centre;
        ext_.head.fill(node);
        ext_.headDead.fill(false);
        core_.rStar = baseRadius();  // heights count from the new anchor
        ++counters_.stats.reanchors;
        moved = true;
    }
    counters_.stats.reanchorSeconds += since(t0);
    return moved;
}

bool MabRrt::connectAvailable(std::size_t h) {
    if (!ext_.headDead[h]) return true;
    // A dead probe would repeat the same blocked motion; it comes back once the axis rests on twice the data.
    const std::size_t n = core_.pca->sampleCount();
    if (n < 2 * ext_.deadAtSamples[h] || n < ext_.deadAtSamples[h] + kReviveSamples) return false;
    ext_.headDead[h] = false;
    ext_.head[h] = core_.anchor;
    return true;
}

double MabRrt::connect(const Context& ctx, int direction, ob::State* target, ob::State* reached, bool* valid) {
    *valid = false;
    const std::size_t h = direction > 0 ? 0 : 1;
    if (!connectAvailable(h)) return 0.0;
    Motion* from = ext_.head[h];
    const Eigen::VectorXd a = (direction > 0 ? 1.0 : -1.0) * core_.pca->axis();
    const double minProgress = p_.minProgressFraction * core_.rStar;
    Motion* end = nullptr;
    double travel = 0.0;
    if (p_.connectSlides && p_.probeSlides > 0 && !rotationInUse())  // slides: translation only
        end = slideProbe(ctx, from, a, direction > 0 ? kConnectPositive : kConnectNegative, p_.probeSlides,
                         probeBackoff(), 0.0, &travel);
    else if (rotationInUse()) {
        DisplacementView local = view_;  // rotation vectors about the head's own orientation (more than pi in all)
        local.setReference(from->state);
        travel = probe(ctx.withView(local), from, a, target, reached);
    } else
        travel = probe(ctx, from, a, target, reached);
    if (travel < minProgress) {
        // Blocked at once. Where the head has moved away from the anchor, the passage may bend here.
        if (p_.reanchor && from != core_.anchor && reanchorAt(ctx, from, a)) return 0.0;
        ext_.headDead[h] = true;  // from the anchor it would retrace the same line: wait for a better axis
        ext_.deadAtSamples[h] = core_.pca->sampleCount();
        return 0.0;
    }
    *valid = true;
    if (end == nullptr) {
        end = addMotion(reached, from, direction > 0 ? kConnectPositive : kConnectNegative);
        checkGoal(end);
    }
    ext_.head[h] = end;
    if (rotationInUse() && p_.connectEndProbes > 0 && goalMotion_ == nullptr) {
        ++counters_.stats.endProbes;  // turned (or moved) along the screw: the pull may start here
        probeFrom(ctx, end, p_.connectEndProbes, kEndProbeDepth);
    }
    return p_.rewardConnect * travel / sceneScaleUsed_;
}

}  // namespace unbolt::planners
