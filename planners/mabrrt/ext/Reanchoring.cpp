// Re-anchoring (Reanchoring.h): sphere batches at r* around the node where a connect probe was blocked at once;
// the valid samples ahead of the incoming probe become the new anchor's children and its PCA.
#include "planners/mabrrt/ext/Reanchoring.h"

#include <chrono>
#include <memory>
#include <vector>

namespace unbolt::planners::mabrrt {

namespace ob = ompl::base;

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
/// A re-anchoring batch is enough once this many samples per dimension point ahead (a forward cap's axis).
constexpr std::size_t kReanchorSamplesPerDimension = 4;
}  // namespace

bool Reanchoring::at(const Context& ctx, Motion* node, const Eigen::VectorXd& incoming) {
    const auto t0 = Clock::now();
    const Eigen::VectorXd centre = core_.view.get(node->state);
    const std::size_t wanted = kReanchorSamplesPerDimension * core_.view.dimension();
    std::vector<Eigen::VectorXd> valid, ahead;
    std::size_t checks = 0;
    for (unsigned int b = 0; b < p_.reanchorBatches && ahead.size() < wanted; ++b) {
        valid.clear();
        core_.search->validityRate(node->state, core_.baseRadius(), &valid, &checks);
        for (const auto& q : valid) {
            const Eigen::VectorXd o = q - centre;
            const double n = o.norm();
            if (n > 0.0 && o.dot(incoming) >= p_.backwardCos * n * incoming.norm()) ahead.push_back(q);
        }
    }
    ctx.counters().motionChecks += checks;
    ctx.stats().growthChecks += checks;
    ctx.stats().reanchorChecks += checks;
    bool moved = false;
    if (!ahead.empty()) {
        auto pca = std::make_unique<PcaCylinderSampler>(core_.view.dimension());
        pca->setRadiusQuantile(core_.p.radiusQuantile);
        pca->setIsotropyRatio(core_.p.isotropyRatio);
        pca->setRadiusFloor(core_.p.radiusFloor * core_.baseRadius());
        ob::State* tmp = core_.si->allocState();
        for (const auto& q : ahead) {
            core_.si->copyState(tmp, node->state);
            core_.view.set(tmp, q);
            Motion* m = core_.tree.add(tmp, node, kTagReanchor);  // valid motions: tree edges, as the burn-in's
            pca->addSample(q - centre);
            core_.tree.checkGoal(m);
        }
        core_.si->freeState(tmp);
        pca->recompute();
        core_.pca = std::move(pca);
        core_.moveAnchor(node, centre);  // the connect arms restart there
        core_.rStar = core_.baseRadius();  // heights count from the new anchor
        ++ctx.stats().reanchors;
        moved = true;
    }
    ctx.stats().reanchorSeconds += since(t0);
    return moved;
}

}  // namespace unbolt::planners::mabrrt
