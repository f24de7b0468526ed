#pragma once
// Local scale and direction along the tree (local_stall; an extension of MabRrt, LocalScale.cpp).
//
// Where the tree's frontier stalls, Alg. 1's scale search and the PCA run again at a frontier node, in the core's
// displacement (translation, and in SE(3) rho x the rotation vector about the node's own orientation), and two arms
// sample Alg. 2's cylinders along +- that local axis from the node. The bandit decides between them and the others
// on the paper's rewards: a valid local cylinder sample earns reward_pca / (its distance from the local anchor / L).
//
// Stall: local_stall loop iterations in which the tree's reach (the largest displacement of a node from the start,
// in the core's view) did not grow by half the scale search's r*. Node: the node of largest reach that is not
// within that r* of a node searched before. The PCA leaves out the samples that point back along the way the tree
// came (local_backward_cos). Cost: a search starts only while the searches' motion checks are at most local_share
// of the rest of the loop's, and at most local_searches run per clear().
//
// Invariant: every node it adds is a motion the validator accepted (a search's valid sample, a child of its node;
// a pull's steered sample, a child of its nearest node).
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "planners/PcaCylinderSampler.h"
#include "planners/TranslationView.h"
#include "planners/mabrrt/Arm.h"
#include "planners/mabrrt/Core.h"

namespace unbolt::planners::mabrrt {

/// PlannerData tag of a local search's sample or a local arm's node.
constexpr int kTagLocal = 10;

/// What the local scale searches did (MabRrt::localScaleStats()).
struct LocalScaleStats {
    std::size_t searches{0};  ///< Alg. 1 runs at frontier nodes where the tree stalled
    std::size_t anchors{0};   ///< of them, with samples ahead: the local arms sample there
    std::size_t checks{0};    ///< motion checks of the searches
    std::size_t pulls{0};     ///< pulls of the local arms
    std::size_t valid{0};     ///< of them, valid (a node added)
};

/// The stall detection, the searches and the local axis the two arms share.
class LocalScale {
public:
    explicit LocalScale(Core& core) : core_(core) {}
    void clear();
    const LocalScaleStats& stats() const { return stats_; }
    bool hasAnchor() const { return anchor_ != nullptr && pca_ != nullptr; }
    /// After each loop iteration: the reach of the nodes added, and a search where it stalls.
    void observe(const Context& ctx);
    /// One pull of the local cylinder along `direction` (+1 / -1) x the local axis; returns the reward.
    double pull(const Context& ctx, int direction, ompl::base::State* sample, ompl::base::State* scratch, bool* valid);

private:
    double reachOf(const Motion* motion) const;
    Motion* frontier() const;
    /// The first ancestor of `node` at least `distance` from it in the core's view (the start if none is).
    const Motion* behind(const Motion* node, double distance) const;
    /// Alg. 1 and the PCA at `node`; its valid samples join the tree as the node's children.
    void search(const Context& ctx, Motion* node);

    Core& core_;
    std::size_t seen_{0};  // motions whose reach was taken
    double reach_{0.0};
    std::size_t lastGain_{0};  // iteration of the last progress (or search)
    bool started_{false};
    std::size_t loopChecks0_{0};             // motion checks when the loop started
    std::vector<Eigen::VectorXd> searched_;  // where the searches ran (core view)
    Motion* anchor_{nullptr};                // the last search's node
    DisplacementView view_;                  // its displacement (rotation about it)
    Eigen::VectorXd centre_;                 // the anchor in view_
    std::unique_ptr<PcaCylinderSampler> pca_;
    double searchRadius_{0.0};  // r* of the anchor's search
    double rStar_{0.0};         // the local cylinders' height, grown to the tree as the core's
    std::size_t misses_{0};
    LocalScaleStats stats_;
};

/// One arm per sense of the local axis.
class LocalAxisArm : public Arm {
public:
    LocalAxisArm(std::shared_ptr<LocalScale> local, int direction) : local_(std::move(local)), direction_(direction) {}
    const char* name() const override { return direction_ > 0 ? "local +axis" : "local -axis"; }
    bool available() override { return local_->hasAnchor(); }
    /// Pulled once at each new anchor before the bandit decides again (its window has no pull of it there).
    bool pullNow() const override { return local_->hasAnchor() && pulledAt_ != local_->stats().anchors; }
    void afterIteration(const Context& ctx) override {
        if (direction_ > 0) local_->observe(ctx);  // one of the two arms watches
    }
    void clear() override {
        pulledAt_ = 0;
        local_->clear();
    }
    double pull(const Context& ctx, ompl::base::State* a, ompl::base::State* b, bool* valid) override {
        pulledAt_ = local_->stats().anchors;
        return local_->pull(ctx, direction_, a, b, valid);
    }

private:
    std::shared_ptr<LocalScale> local_;
    int direction_;
    std::size_t pulledAt_{0};  // the anchor (count) of the last pull
};

}  // namespace unbolt::planners::mabrrt
