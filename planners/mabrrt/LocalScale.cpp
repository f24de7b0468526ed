// MabRrt's local scale and direction along the tree (local_stall): where the tree's frontier stalls, Alg. 1's
// scale search and the PCA run again at a frontier node, in the core's displacement (translation, and in SE(3)
// rho x the rotation vector about the node's own orientation), and two more arms sample Alg. 2's cylinders
// along +- that local axis from the node. The bandit decides between them and the others on the paper's
// rewards: a valid cylinder sample earns reward_pca / (its distance from the local anchor / L).
//
// Stall: local_stall loop iterations in which the tree's reach (the largest displacement of a node from the
// start) did not grow by kReachGain x the scale search's r*. Node: the node of largest reach not within that
// r* of a node searched before. Cost: a search runs only while the local searches' motion checks are at most
// local_share of the loop's, and at most local_searches of them per clear().
#include <algorithm>
#include <memory>
#include <vector>

#include "planners/MabRrt.h"

namespace unbolt::planners {

namespace ob = ompl::base;

namespace {
/// The reach must grow by this x r* to count as progress.
constexpr double kReachGain = 0.5;
}  // namespace

class MabRrt::LocalScale {
public:
    explicit LocalScale(MabRrt& planner) : m_(planner) {}

    void clear() {
        seen_ = 0;
        reach_ = 0.0;
        lastGain_ = 0;
        anchor_ = nullptr;
        pca_.reset();
        searched_.clear();
        stats_ = mabrrt::LocalScaleStats{};
        loopChecks0_ = 0;
        started_ = false;
    }
    const mabrrt::LocalScaleStats& stats() const { return stats_; }
    bool hasAnchor() const { return anchor_ != nullptr && pca_ != nullptr; }

    /// After each loop iteration: the reach of the nodes added, and a search where it stalls.
    void observe(const Context& ctx) {
        if (!m_.core_.initialised || m_.goalMotion_ != nullptr) return;
        const std::size_t iteration = m_.core_.iterations;
        if (!started_) {
            started_ = true;
            lastGain_ = iteration;
            loopChecks0_ = m_.counters_.motionChecks;
        }
        const double gain = kReachGain * m_.baseRadius();
        for (; seen_ < m_.motions_.size(); ++seen_) {
            const double d = reachOf(m_.motions_[seen_]);
            if (d > reach_ + gain) {
                reach_ = d;
                lastGain_ = iteration;
            }
        }
        const auto& p = m_.p_;
        if (iteration - lastGain_ < p.localStall || stats_.searches >= p.localSearches) return;
        const std::size_t loopChecks = m_.counters_.motionChecks - loopChecks0_;
        if (static_cast<double>(stats_.checks) > p.localShare * static_cast<double>(loopChecks - stats_.checks)) return;
        lastGain_ = iteration;  // the next search waits another local_stall iterations
        Motion* node = frontier();
        if (node != nullptr) search(ctx, node);
    }

    /// One pull of the local cylinder along direction (+1 / -1) x the local axis.
    double pull(const Context& ctx, int direction, ob::State* rstate, ob::State* xstate, bool* valid) {
        *valid = false;
        if (!hasAnchor()) return 0.0;
        const auto& p = m_.p_;
        ++stats_.pulls;
        double height = 0.0;
        const Eigen::VectorXd offset = pca_->sample(direction, rStar_, rStar_ * (1.0 + p.delta), &height);
        m_.si_->copyState(rstate, anchor_->state);
        view_.set(rstate, centre_ + offset);
        auto* probe = new Motion;  // the nearest node to the sample (the tree's distance)
        probe->state = rstate;
        Motion* near = m_.nn_->nearest(probe);
        probe->state = nullptr;
        delete probe;
        ob::State* dstate = rstate;
        const double d = m_.si_->distance(near->state, rstate);
        if (d > p.range) {
            m_.si_->getStateSpace()->interpolate(near->state, rstate, p.range / d, xstate);
            dstate = xstate;
        }
        *valid = d > 0.0 && m_.si_->satisfiesBounds(dstate) && ctx.checkMotion(near->state, dstate);
        misses_ = *valid ? 0 : misses_ + 1;
        if (p.rStarShrinkAfter > 0 && misses_ >= p.rStarShrinkAfter) {
            rStar_ = std::max(searchRadius_, rStar_ / p.shrink);
            misses_ = 0;
        }
        if (!*valid) return 0.0;
        ++stats_.valid;
        Motion* m = m_.addMotion(dstate, near, kTagLocal);
        const Eigen::VectorXd reached = view_.get(m->state) - centre_;
        pca_->addSample(reached);
        pca_->recompute();
        rStar_ = std::min(std::max(rStar_, std::abs(reached.dot(pca_->axis()))), m_.rmax_);
        m_.checkGoal(m);
        return p.rewardPca / (std::max(reached.norm(), m_.rmin_) / m_.sceneScaleUsed_);
    }

private:
    double reachOf(const Motion* motion) const {
        return (m_.view_.get(motion->state) - m_.core_.startTranslation).norm();
    }

    /// The node of largest reach that is not within r* of a node searched before.
    Motion* frontier() const {
        const double r = m_.baseRadius();
        Motion* best = nullptr;
        double bestReach = -1.0;
        for (Motion* motion : m_.motions_) {
            const double d = reachOf(motion);
            if (d <= bestReach) continue;
            const Eigen::VectorXd at = m_.view_.get(motion->state);
            const bool near = std::any_of(searched_.begin(), searched_.end(),
                                          [&](const Eigen::VectorXd& s) { return (s - at).norm() <= r; });
            if (near) continue;
            best = motion;
            bestReach = d;
        }
        return best;
    }

    /// The first ancestor of `node` at least `distance` from it in the core's view (the start if none is).
    const Motion* behind(const Motion* node, double distance) const {
        const Eigen::VectorXd at = m_.view_.get(node->state);
        const Motion* m = node;
        while (m->parent != nullptr && (m_.view_.get(m->state) - at).norm() < distance) m = m->parent;
        return m;
    }

    /// Alg. 1 and the PCA at `node`; its valid samples join the tree as the node's children.
    void search(const Context& ctx, Motion* node) {
        const auto& p = m_.p_;
        searched_.push_back(m_.view_.get(node->state));
        DisplacementView view = m_.view_;  // the core's displacement, rotation vectors about the node
        view.setReference(node->state);
        ScaleSearchParams sp = p.search();
        sp.r0 = m_.baseRadius();  // from the scale found at the start: a few steps where the passage is alike
        sp.rmin = m_.rmin_;
        sp.rmax = m_.rmax_;
        sp.minValidSamples = std::max<unsigned int>(p.burnInMinSamples, 2 * view.dimension());
        ScaleSearch searcher(m_.si_, sp, view);
        const ob::PlannerTerminationCondition& stop = ctx.ptc();
        ScaleSearchResult result = searcher.run(node->state, &stop);
        ++stats_.searches;
        stats_.checks += result.motionChecks;
        ctx.counters().motionChecks += result.motionChecks;
        m_.counters_.stats.growthChecks += result.motionChecks;
        const Eigen::VectorXd centre = view.get(node->state);
        // The PCA sees the samples ahead: not those pointing back along the way the tree came (the passage
        // behind a bend would tilt the axis into the wall).
        const Eigen::VectorXd incoming = centre - view.get(behind(node, 2.0 * result.radius)->state);
        std::vector<Eigen::VectorXd> ahead;
        for (const auto& q : result.validPoints) {
            const Eigen::VectorXd o = q - centre;
            const double n = o.norm() * incoming.norm();
            if (!(n > 0.0) || o.dot(incoming) >= p.localBackwardCos * n) ahead.push_back(o);
        }
        if (ahead.empty()) return;
        auto pca = std::make_unique<PcaCylinderSampler>(view.dimension());
        pca->setRadiusQuantile(p.radiusQuantile);
        pca->setIsotropyRatio(p.isotropyRatio);
        pca->setRadiusFloor(p.radiusFloor * result.radius);
        ob::State* tmp = m_.si_->allocState();
        for (const auto& q : result.validPoints) {
            m_.si_->copyState(tmp, node->state);
            view.set(tmp, q);
            Motion* m = m_.addMotion(tmp, node, kTagLocal);  // checked motions from the node, as the burn-in's
            if (m_.checkGoal(m)) break;
        }
        for (const auto& o : ahead) pca->addSample(o);
        m_.si_->freeState(tmp);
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

    MabRrt& m_;
    std::size_t seen_{0};        // motions_ whose reach was taken
    double reach_{0.0};
    std::size_t lastGain_{0};    // iteration of the last progress (or search)
    bool started_{false};
    std::size_t loopChecks0_{0};  // motion checks when the loop started
    std::vector<Eigen::VectorXd> searched_;  // where the searches ran (core view)
    Motion* anchor_{nullptr};    // the last search's node
    DisplacementView view_;      // its displacement (rotation about it)
    Eigen::VectorXd centre_;     // the anchor in view_
    std::unique_ptr<PcaCylinderSampler> pca_;
    double searchRadius_{0.0};   // r* of the anchor's search
    double rStar_{0.0};          // the local cylinders' height, grown to the tree as the core's
    std::size_t misses_{0};
    mabrrt::LocalScaleStats stats_;
};

/// One arm per sense of the local axis.
class MabRrt::LocalAxisArm : public mabrrt::Arm {
public:
    LocalAxisArm(LocalScale& local, int direction) : local_(local), direction_(direction) {}
    const char* name() const override { return direction_ > 0 ? "local +axis" : "local -axis"; }
    bool available() override { return local_.hasAnchor(); }
    /// Pulled once at each new anchor before the bandit decides again (its window has no pull of it there).
    bool pullNow() const override { return local_.hasAnchor() && pulledAt_ != local_.stats().anchors; }
    void clear() override {
        pulledAt_ = 0;
        local_.clear();
    }
    double pull(const Context& ctx, ob::State* a, ob::State* b, bool* valid) override {
        pulledAt_ = local_.stats().anchors;
        return local_.pull(ctx, direction_, a, b, valid);
    }

private:
    LocalScale& local_;
    int direction_;
    std::size_t pulledAt_{0};  // the anchor (count) of the last pull
};

void MabRrt::addLocalArms() {
    local_ = std::make_shared<LocalScale>(*this);
    arms_.push_back(std::make_unique<LocalAxisArm>(*local_, 1));
    arms_.push_back(std::make_unique<LocalAxisArm>(*local_, -1));
}

void MabRrt::observeLocal(const Context& ctx) {
    if (local_) local_->observe(ctx);
}

mabrrt::LocalScaleStats MabRrt::localScaleStats() const { return local_ ? local_->stats() : mabrrt::LocalScaleStats{}; }

}  // namespace unbolt::planners
