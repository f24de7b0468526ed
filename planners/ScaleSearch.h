#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "planners/SphereSampler.h"
#include "planners/TranslationView.h"

namespace unbolt::planners {

/// Parameters of Alg. 1 (absolute lengths; MabRrt derives them from the scene scale L).
struct ScaleSearchParams {
    double r0{1.0};
    double rmin{1e-6};
    double rmax{25.0};
    unsigned int batchSize{64};
    /// Too valid -> r <- r * growth. The paper's table prints g = e^-0.7, which would shrink
    /// on both branches; docs/design.md (MAB-RRT, `growth`): grow by e^0.7.
    double growth{std::exp(0.7)};
    /// Too invalid -> r <- r / shrink.
    double shrink{std::exp(0.9)};
    unsigned int maxSteps{50};
    double alphaMin{0.1};
    double alphaMax{0.5};
    double fiboJitter{SphereSampler::kDefaultJitter};
    /// Not in the paper (0 = exactly Alg. 1): after convergence, draw further batches at r*
    /// until this many valid samples are gathered (at most maxSteps extra batches). A single
    /// batch at validity 0.1 leaves ~6 samples, too few for a stable principal axis.
    unsigned int minValidSamples{0};
};

/// One grow/shrink step, for the convergence plot.
struct ScaleSearchStep {
    double radius{0.0};
    double validityRate{0.0};
    std::size_t valid{0};
    std::size_t total{0};
};

struct ScaleSearchResult {
    double radius{0.0};      ///< r*
    bool converged{false};   ///< a batch's validity rate fell inside [alphaMin, alphaMax]
    bool interrupted{false}; ///< the termination condition stopped the search
    /// Valid sample translations (absolute, not offsets; the view's coordinates). As Alg. 1: batches of the shrink
    /// branch and the converged batch; without convergence also the last batch's valid ones.
    std::vector<Eigen::VectorXd> validPoints;
    std::vector<ScaleSearchStep> history;  ///< grow/shrink steps (not the extra batches)
    std::size_t extraBatches{0};           ///< batches drawn at r* for minValidSamples
    std::size_t motionChecks{0};
};

/// Alg. 1, "Finding High Information Entropy Scale": grow-shrink search for a radius at
/// which the share of collision-free straight motions from the start lies in
/// [alphaMin, alphaMax]. Sphere samples move the translation subspace only (other
/// components keep the start's values). A sample is valid iff it lies inside the state
/// space bounds and si->checkMotion(start, sample) holds.
///
/// Choices where Alg. 1 is open:
/// - r is clipped to [rmin, rmax] after every update; when clipping leaves r unchanged
///   (pinned at a bound), the search stops early: further steps would test the same radius.
/// - Without convergence, r* = the last radius (clipped) and the valid samples are those
///   Alg. 1 accumulates plus the last batch's valid ones (so PCA has data in free space).
class ScaleSearch {
public:
    ScaleSearch(ompl::base::SpaceInformationPtr si, const ScaleSearchParams& params);
    /// The same search in another displacement: `view` in Rotation mode searches an angular
    /// radius (rotation-only motions), in Full mode draws joint translation + scaled rotation samples.
    ScaleSearch(ompl::base::SpaceInformationPtr si, const ScaleSearchParams& params, const DisplacementView& view);

    /// Throws std::invalid_argument naming the first bad parameter.
    static void validate(const ScaleSearchParams& params);

    const ScaleSearchParams& params() const { return params_; }
    void setParams(const ScaleSearchParams& params);

    /// Runs the search around `start`. `ptc` (optional) is polled between batches.
    ScaleSearchResult run(const ompl::base::State* start, const ompl::base::PlannerTerminationCondition* ptc = nullptr);

    /// Validity of one batch around `start` at `radius`; valid translations are appended.
    double validityRate(const ompl::base::State* start, double radius, std::vector<Eigen::VectorXd>* valid,
                        std::size_t* checks = nullptr);

private:
    ompl::base::SpaceInformationPtr si_;
    ScaleSearchParams params_;
    DisplacementView view_;
    SphereSampler sphere_;
};

}  // namespace unbolt::planners
