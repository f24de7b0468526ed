#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

#include "planners/MabRrtTrace.h"
#include "planners/PcaCylinderSampler.h"
#include "planners/ScaleSearch.h"
#include "planners/SlidingWindowUcb.h"
#include "planners/SphereSampler.h"
#include "planners/TranslationView.h"

namespace unbolt::planners {

/// Scale-invariant MAB-RRT (Alg. 3 of the paper) as an OMPL geometric planner.
///
/// First solve(): grow-shrink scale search around the first start (Alg. 1); its valid
/// samples join the tree as children of the start; PCA of them gives the escape axis.
/// Then an RRT whose sample comes, each iteration, from the arm a sliding-window UCB
/// bandit picks: 0 uniform (the space's StateSampler, whole space), 1 pc-positive and
/// 2 pc-negative (Alg. 2 cylinders along +axis / -axis, translation only, other
/// components = start). Every length default is a fraction of the scene scale L.
///
/// Choices where the paper is open (each a parameter):
/// - scene_scale: L; 0 = the largest side of the translation-subspace bounds.
/// - range: RRT steering distance; 0 = OMPL SelfConfig default (0.2 x maximum extent),
///   as OMPL's RRT, which the paper builds on.
/// - delta: cylinder extension h_ext = delta r*; the paper gives no value, default 1.
/// - cylinder_radius_quantile / cylinder_radius_floor: R = that quantile of the valid
///   offsets' distances from the axis, at least floor x (r* of the scale search).
/// - burn_in_min_samples (64; 0 = Alg. 1 exactly): extra batches at r* until that many
///   valid burn-in samples exist, so the first principal axis is not a 6-sample estimate.
/// - pca_isotropy_ratio (1.5; 1 = off): near-isotropic valid clouds (a peg resting on a
///   blind bore's bottom sees a valid half-sphere) use the mean offset's direction.
/// - r* grows to the cylinder height of a valid PCA sample, clipped to rmax.
/// - Rewards use translation distances from the start divided by L; a PCA reward's
///   distance is floored at rmin (no division by 0).
/// - goal_bias (default 0, the paper has none): the uniform arm draws a goal sample with
///   this probability when the goal is a GoalSampleableRegion.
/// - No approximate solutions: a run that does not reach the goal returns TIMEOUT.
/// - A scale search cut short by the termination condition is discarded; the next
///   solve() starts it again.
/// - Spaces without an R^N translation subspace: only the uniform arm (plain RRT).
class MabRrt : public ompl::base::Planner {
public:
    enum Arm : int { kUniform = 0, kPcPositive = 1, kPcNegative = 2 };
    static constexpr std::size_t kArms = 3;
    /// PlannerData vertex tags: the arm that added the vertex, or these.
    static constexpr int kTagBurnIn = 3;
    static constexpr int kTagStart = 4;

    explicit MabRrt(const ompl::base::SpaceInformationPtr& si);
    ~MabRrt() override;

    using ompl::base::Planner::solve;  // keep solve(double seconds) visible
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    // --- parameters (declared with declareParam under the names in quotes) ---
    void setFiboJitter(double v) { fiboJitter_ = v; }                    ///< "fibo_jitter", pi/8
    double getFiboJitter() const { return fiboJitter_; }
    void setR0Fraction(double v) { r0Fraction_ = v; }                    ///< "r0_fraction", 0.1 (r0 = 0.1 L)
    double getR0Fraction() const { return r0Fraction_; }
    void setRminFraction(double v) { rminFraction_ = v; }                ///< "rmin_fraction", 1e-7
    double getRminFraction() const { return rminFraction_; }
    void setRmaxFraction(double v) { rmaxFraction_ = v; }                ///< "rmax_fraction", 2.5
    double getRmaxFraction() const { return rmaxFraction_; }
    void setBatchSize(unsigned int v) { batchSize_ = v; }                ///< "batch_size", 64
    unsigned int getBatchSize() const { return batchSize_; }
    void setGrowth(double v) { growth_ = v; }                            ///< "growth", e^0.7
    double getGrowth() const { return growth_; }
    void setShrink(double v) { shrink_ = v; }                            ///< "shrink", e^0.9
    double getShrink() const { return shrink_; }
    void setMaxSteps(unsigned int v) { maxSteps_ = v; }                  ///< "max_steps", 50
    unsigned int getMaxSteps() const { return maxSteps_; }
    void setAlphaMin(double v) { alphaMin_ = v; }                        ///< "alpha_min", 0.1
    double getAlphaMin() const { return alphaMin_; }
    void setAlphaMax(double v) { alphaMax_ = v; }                        ///< "alpha_max", 0.5
    double getAlphaMax() const { return alphaMax_; }
    void setWindow(unsigned int v) { window_ = v; }                      ///< "window", 256
    unsigned int getWindow() const { return window_; }
    void setBeta(double v) { beta_ = v; }                                ///< "beta", sqrt(2)
    double getBeta() const { return beta_; }
    void setRewardUniform(double v) { rewardUniform_ = v; }              ///< "reward_uniform", 1e8
    double getRewardUniform() const { return rewardUniform_; }
    void setRewardPca(double v) { rewardPca_ = v; }                      ///< "reward_pca", 5
    double getRewardPca() const { return rewardPca_; }
    void setDelta(double v) { delta_ = v; }                              ///< "delta", 1
    double getDelta() const { return delta_; }
    void setRange(double v) { range_ = v; }                              ///< "range", 0 = auto
    double getRange() const { return range_; }
    void setGoalBias(double v) { goalBias_ = v; }                        ///< "goal_bias", 0
    double getGoalBias() const { return goalBias_; }
    void setSceneScale(double v) { sceneScale_ = v; }                    ///< "scene_scale", 0 = auto
    double getSceneScale() const { return sceneScale_; }
    void setCylinderRadiusQuantile(double v) { radiusQuantile_ = v; }    ///< "cylinder_radius_quantile", 0.9
    double getCylinderRadiusQuantile() const { return radiusQuantile_; }
    void setCylinderRadiusFloor(double v) { radiusFloor_ = v; }          ///< "cylinder_radius_floor", 0.05
    double getCylinderRadiusFloor() const { return radiusFloor_; }
    void setBurnInMinSamples(unsigned int v) { burnInMinSamples_ = v; }   ///< "burn_in_min_samples", 64
    unsigned int getBurnInMinSamples() const { return burnInMinSamples_; }
    void setPcaIsotropyRatio(double v) { isotropyRatio_ = v; }           ///< "pca_isotropy_ratio", 1.5
    double getPcaIsotropyRatio() const { return isotropyRatio_; }
    void setTrace(bool v) { traceEnabled_ = v; }                              ///< "trace", false
    bool getTrace() const { return traceEnabled_; }

    // --- state of the search, for diagnostics, plots and tests ---
    /// L actually used (after the automatic default).
    double sceneScaleInUse() const { return sceneScaleUsed_; }
    bool initialised() const { return initialised_; }
    double rStar() const { return rStar_; }
    double cylinderRadius() const { return pca_ ? pca_->radius() : 0.0; }
    Eigen::VectorXd axis() const;
    const ScaleSearchResult& scaleSearchResult() const { return scaleResult_; }
    const MabRrtTrace& trace() const { return trace_; }
    const SlidingWindowUcb& bandit() const { return bandit_; }
    std::size_t iterations() const { return iterations_; }
    /// checkMotion calls made by this planner (scale search included) since clear().
    std::size_t motionChecks() const { return motionChecks_; }
    std::size_t treeSize() const { return motions_.size(); }
    const std::array<std::size_t, kArms>& armPulls() const { return armPulls_; }
    const std::array<std::size_t, kArms>& armValid() const { return armValid_; }

private:
    struct Motion {
        ompl::base::State* state{nullptr};
        Motion* parent{nullptr};
        int tag{0};
    };

    Motion* addMotion(const ompl::base::State* state, Motion* parent, int tag);
    bool initialise(const ompl::base::PlannerTerminationCondition& ptc);
    /// True if the motion's state satisfies the goal (and records it as the solution).
    bool checkGoal(Motion* motion);
    void freeMemory();

    // parameters
    double fiboJitter_{SphereSampler::kDefaultJitter};
    double r0Fraction_{0.1};
    double rminFraction_{1e-7};
    double rmaxFraction_{2.5};
    unsigned int batchSize_{64};
    double growth_{std::exp(0.7)};
    double shrink_{std::exp(0.9)};
    unsigned int maxSteps_{50};
    double alphaMin_{0.1};
    double alphaMax_{0.5};
    unsigned int window_{256};
    double beta_{SlidingWindowUcb::kDefaultBeta};
    double rewardUniform_{1e8};
    double rewardPca_{5.0};
    double delta_{1.0};
    double range_{0.0};
    double goalBias_{0.0};
    double sceneScale_{0.0};
    double radiusQuantile_{0.9};
    double radiusFloor_{0.05};
    unsigned int burnInMinSamples_{64};
    double isotropyRatio_{1.5};
    bool traceEnabled_{false};

    // search state
    TranslationView view_;
    ompl::base::StateSamplerPtr sampler_;
    std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
    std::vector<Motion*> motions_;  // insertion order
    Motion* root_{nullptr};
    Motion* goalMotion_{nullptr};
    std::unique_ptr<PcaCylinderSampler> pca_;
    SlidingWindowUcb bandit_;
    ScaleSearchResult scaleResult_;
    MabRrtTrace trace_;
    Eigen::VectorXd startTranslation_;
    double sceneScaleUsed_{0.0};
    double rStar_{0.0};
    double rmin_{0.0};
    double rmax_{0.0};
    bool initialised_{false};
    std::size_t iterations_{0};
    std::size_t motionChecks_{0};
    std::array<std::size_t, kArms> armPulls_{};
    std::array<std::size_t, kArms> armValid_{};
    ompl::RNG rng_;
};

}  // namespace unbolt::planners
