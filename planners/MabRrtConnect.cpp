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
        restartConnectArms(node);
        core_.rStar = baseRadius();  // heights count from the new anchor
        ++counters_.stats.reanchors;
        moved = true;
    }
    counters_.stats.reanchorSeconds += since(t0);
    return moved;
}

/// Connect arm (+1 / -1): one straight probe along the escape axis from its head (the end of its last probe,
/// the anchor after Alg. 1 or a re-anchoring). Blocked at once it dies (it would retrace the same line) until the
/// axis rests on more samples, or re-anchors where its head had moved.
class MabRrt::ConnectArm : public mabrrt::Arm {
public:
    ConnectArm(MabRrt& planner, int direction) : m_(planner), direction_(direction) {}
    const char* name() const override { return direction_ > 0 ? "connect +axis" : "connect -axis"; }
    bool pullFirst() const override { return m_.p_.connectFirst; }
    void clear() override {
        head_ = nullptr;
        dead_ = false;
        deadAt_ = 0;
    }
    /// Probes start at `node` again.
    void restartAt(Motion* node) {
        head_ = node;
        dead_ = false;
    }

    /// A dead probe would repeat the same blocked motion; it comes back (at the anchor) once the axis rests on
    /// twice the data.
    bool available() override {
        if (!dead_) return true;
        const std::size_t n = m_.core_.pca->sampleCount();
        if (n < 2 * deadAt_ || n < deadAt_ + kReviveSamples) return false;
        dead_ = false;
        head_ = m_.core_.anchor;
        return true;
    }

    double pull(const Context& ctx, ob::State* target, ob::State* reached, bool* valid) override {
        *valid = false;
        if (!available()) return 0.0;
        const auto& p = m_.p_;
        const int tag = direction_ > 0 ? kConnectPositive : kConnectNegative;
        Motion* from = head_;
        const Eigen::VectorXd a = (direction_ > 0 ? 1.0 : -1.0) * m_.core_.pca->axis();
        const double minProgress = p.minProgressFraction * m_.core_.rStar;
        Motion* end = nullptr;
        double travel = 0.0;
        if (p.connectSlides && p.probeSlides > 0 && !m_.rotationInUse())  // slides: translation only
            end = m_.slideProbe(ctx, from, a, tag, p.probeSlides, m_.probeBackoff(), 0.0, &travel);
        else if (m_.rotationInUse()) {
            DisplacementView local = m_.view_;  // rotation vectors about the head's own orientation (> pi in all)
            local.setReference(from->state);
            travel = m_.probe(ctx.withView(local), from, a, target, reached);
        } else
            travel = m_.probe(ctx, from, a, target, reached);
        if (travel < minProgress) {
            // Blocked at once. Where the head has moved away from the anchor, the passage may bend here.
            if (p.reanchor && from != m_.core_.anchor && m_.reanchorAt(ctx, from, a)) return 0.0;
            dead_ = true;  // from the anchor it would retrace the same line: wait for a better axis
            deadAt_ = m_.core_.pca->sampleCount();
            return 0.0;
        }
        *valid = true;
        if (end == nullptr) {
            end = m_.addMotion(reached, from, tag);
            m_.checkGoal(end);
        }
        head_ = end;
        if (m_.rotationInUse() && p.connectEndProbes > 0 && m_.goalMotion_ == nullptr) {
            ++ctx.stats().endProbes;  // turned (or moved) along the screw: the pull may start here
            m_.probeFrom(ctx, end, p.connectEndProbes, kEndProbeDepth);
        }
        return p.rewardConnect * travel / m_.sceneScaleUsed_;
    }

private:
    MabRrt& m_;
    int direction_;
    Motion* head_{nullptr};   // where the next probe starts
    bool dead_{false};        // blocked: no probe until re-anchored or the axis is re-estimated
    std::size_t deadAt_{0};   // PCA sample count when the arm died
};

std::unique_ptr<mabrrt::Arm> MabRrt::makeConnectArm(int direction) {
    auto arm = std::make_unique<ConnectArm>(*this, direction);
    connect_[direction > 0 ? 0 : 1] = arm.get();
    return arm;
}

void MabRrt::restartConnectArms(Motion* node) {
    for (ConnectArm* arm : connect_)
        if (arm != nullptr) arm->restartAt(node);
}

}  // namespace unbolt::planners
