#include "planners/mabrrt/ext/LocalScale.h"

#include <algorithm>
#include <cmath>

#include "planners/ScaleSearch.h"

namespace unbolt::planners::mabrrt {

namespace ob = ompl::base;

namespace {
/// The reach must grow by this x r* to count as progress.
constexpr double kReachGain = 0.5;
}  // namespace

void LocalScale::clear() {
    seen_ = 0;
    reach_ = 0.0;
    lastGain_ = 0;
    started_ = false;
    loopChecks0_ = 0;
    searched_.clear();
    anchor_ = nullptr;
    pca_.reset();
    misses_ = 0;
    stats_ = LocalScaleStats{};
}

double LocalScale::reachOf(const Motion* motion) const {
    return (core_.view.get(motion->state) - core_.startTranslation).norm();
}

void LocalScale::observe(const Context& ctx) {
    if (!core_.initialised || core_.tree.solved()) return;
    const std::size_t iteration = core_.iterations;
    if (!started_) {
        started_ = true;
        lastGain_ = iteration;
        loopChecks0_ = ctx.counters().motionChecks;
    }
    const double gain = kReachGain * core_.baseRadius();
    const auto& motions = core_.tree.motions();
    for (; seen_ < motions.size(); ++seen_) {
        const double d = reachOf(motions[seen_]);
        if (d > reach_ + gain) {
            reach_ = d;
            lastGain_ = iteration;
        }
    }
    const auto& p = core_.p;
    if (iteration - lastGain_ < p.localStall || stats_.searches >= p.localSearches) return;
    const std::size_t loopChecks = ctx.counters().motionChecks - loopChecks0_;
    if (static_cast<double>(stats_.checks) > p.localShare * static_cast<double>(loopChecks - stats_.checks)) return;
    lastGain_ = iteration;  // the next search waits another local_stall iterations
    if (Motion* node = frontier()) search(ctx, node);
}

Motion* LocalScale::frontier() const {
    const double r = core_.baseRadius();
    Motion* best = nullptr;
    double bestReach = -1.0;
    for (Motion* motion : core_.tree.motions()) {
        const double d = reachOf(motion);
        if (d <= bestReach) continue;
        const Eigen::VectorXd at = core_.view.get(motion->state);
        const bool near = std::any_of(searched_.begin(), searched_.end(),
                                      [&](const Eigen::VectorXd& s) { return (s - at).norm() <= r; });
        if (near) continue;
        best = motion;
        bestReach = d;
    }
    return best;
}

const Motion* LocalScale::behind(const Motion* node, double distance) const {
    const Eigen::VectorXd at = core_.view.get(node->state);
    const Motion* m = node;
    while (m->parent != nullptr && (core_.view.get(m->state) - at).norm() < distance) m = m->parent;
    return m;
}

void LocalScale::search(const Context& ctx, Motion* node) {
    const auto& p = core_.p;
    searched_.push_back(core_.view.get(node->state));
    DisplacementView view = core_.view;  // the core's displacement, rotation vectors about the node
    view.setReference(node->state);
    ScaleSearchParams sp = p.search();
    sp.r0 = core_.baseRadius();  // from the scale found at the start: a few steps where the passage is alike
    sp.rmin = core_.rmin;
    sp.rmax = core_.rmax;
    sp.minValidSamples = std::max<unsigned int>(p.burnInMinSamples, 2 * view.dimension());
    ScaleSearch searcher(core_.si, sp, view);
    const ScaleSearchResult result = searcher.run(node->state, &ctx.ptc());
    ++stats_.searches;
    stats_.checks += result.motionChecks;
    ctx.counters().motionChecks += result.motionChecks;
    ctx.stats().growthChecks += result.motionChecks;
    const Eigen::VectorXd centre = view.get(node->state);
    // The PCA sees the samples ahead, not those pointing back along the way the tree came (the passage behind a
    // bend would tilt the axis into the wall).
    const Eigen::VectorXd incoming = centre - view.get(behind(node, 2.0 * result.radius)->state);
    std::vector<Eigen::VectorXd> ahead;
    for (const auto& q : result.validPoints) {
        const Eigen::VectorXd o = q - centre;
        const double n = o.norm() * incoming.norm();
        if (!(n > 0.0) || o.dot(incoming) >= p.localBackwardCos * n) ahead.push_back(o);
    }
    ob::State* tmp = core_.si->allocState();
    for (const auto& q : result.validPoints) {  // checked motions from the node, as the burn-in's
        core_.si->copyState(tmp, node->state);
        view.set(tmp, q);
        if (core_.tree.checkGoal(core_.tree.add(tmp, node, kTagLocal))) break;
    }
    core_.si->freeState(tmp);
    if (ahead.empty()) return;
    auto pca = std::make_unique<PcaCylinderSampler>(view.dimension());
    pca->setRadiusQuantile(p.radiusQuantile);
    pca->setIsotropyRatio(p.isotropyRatio);
    pca->setRadiusFloor(p.radiusFloor * result.radius);
    for (const auto& o : ahead) pca->addSample(o);
    pca->recompute();
    pca_ = std::move(pca);
    view_ = view;
    anchor_ = node;
    centre_ = centre;
    searchRadius_ = result.radius;
    rStar_ = result.radius;
    misses_ = 0;
    ++stats_.anchors;
}

double LocalScale::pull(const Context& ctx, int direction, ob::State* sample, ob::State* scratch, bool* valid) {
    *valid = false;
    if (!hasAnchor()) return 0.0;
    const auto& p = core_.p;
    const auto& si = core_.si;
    ++stats_.pulls;
    const Eigen::VectorXd offset = pca_->sample(direction, rStar_, rStar_ * (1.0 + p.delta));
    si->copyState(sample, anchor_->state);
    view_.set(sample, centre_ + offset);
    Motion query;  // the nearest node to the sample (the tree's distance)
    query.state = sample;
    Motion* near = core_.tree.nearest(&query);
    ob::State* target = sample;
    const double d = si->distance(near->state, sample);
    if (d > p.range) {
        si->getStateSpace()->interpolate(near->state, sample, p.range / d, scratch);
        target = scratch;
    }
    *valid = d > 0.0 && si->satisfiesBounds(target) && ctx.checkMotion(near->state, target);
    misses_ = *valid ? 0 : misses_ + 1;
    if (p.rStarShrinkAfter > 0 && misses_ >= p.rStarShrinkAfter) {  // as the core's cylinders
        rStar_ = std::max(searchRadius_, rStar_ / p.shrink);
        misses_ = 0;
    }
    if (!*valid) return 0.0;
    ++stats_.valid;
    Motion* m = core_.tree.add(target, near, kTagLocal);
    const Eigen::VectorXd reached = view_.get(m->state) - centre_;
    pca_->addSample(reached);
    pca_->recompute();
    rStar_ = std::min(std::max(rStar_, std::abs(reached.dot(pca_->axis()))), core_.rmax);
    core_.tree.checkGoal(m);
    return p.rewardPca / (std::max(reached.norm(), core_.rmin) / core_.sceneScaleUsed);
}

}  // namespace unbolt::planners::mabrrt
