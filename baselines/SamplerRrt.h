#pragma once
// RRT whose random states come from one of OMPL's valid-state samplers (bridge test, Gaussian,
// obstacle-based): the "RRT + sampler" baselines of Assemble-Them-All.
#include <cstddef>
#include <memory>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

namespace unbolt::baselines {

/// Which of OMPL's valid-state samplers feeds the tree.
enum class ValidSamplerKind { Bridge, Gaussian, ObstacleBased };

/// "bridge", "gaussian", "obstacle-based".
const char* toString(ValidSamplerKind kind);

/// OMPL's valid-state sampler of that kind, with OMPL's defaults (standard deviation 0.1 x the space's
/// maximum extent for bridge and Gaussian, 100 attempts per sample()).
ompl::base::ValidStateSamplerPtr allocValidSampler(const ompl::base::SpaceInformation* si, ValidSamplerKind kind);

/// OMPL's RRT (ompl::geometric::RRT, 1.5) with one change: a non-goal sample comes from a valid-state
/// sampler instead of the space's uniform StateSampler. When the sampler's sample() fails (it gives up
/// after nr_attempts tries) the iteration is skipped. Everything else is RRT: range (0 = SelfConfig:
/// 0.2 x maximum extent), goal bias 0.05 via GoalSampleableRegion, nearest neighbour from SelfConfig,
/// one checkMotion per extension, approximate solution (closest node) when time runs out.
/// The sampler is local to the planner: the space's state sampler allocator is untouched, so planners
/// sharing the SpaceInformation are unaffected.
///
/// Parameters (declareParam): "range", "goal_bias", "nr_attempts" (OMPL's 100), and for bridge and
/// Gaussian "stddev" (OMPL's 0.1 x maximum extent, resolved at construction so logs record the value).
class SamplerRrt : public ompl::base::Planner {
public:
    SamplerRrt(const ompl::base::SpaceInformationPtr& si, ValidSamplerKind kind);
    ~SamplerRrt() override;

    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    ValidSamplerKind kind() const { return kind_; }

    void setRange(double v) { range_ = v; }                ///< "range", 0 = SelfConfig default
    double getRange() const { return range_; }
    void setGoalBias(double v) { goalBias_ = v; }          ///< "goal_bias", 0.05 (OMPL's RRT)
    double getGoalBias() const { return goalBias_; }
    void setStdDev(double v);                              ///< "stddev" (bridge, Gaussian)
    double getStdDev() const { return stddev_; }
    void setNrAttempts(unsigned int v);                    ///< "nr_attempts", 100
    unsigned int getNrAttempts() const { return attempts_; }

    // --- statistics since clear(), for logs and tests ---
    std::size_t iterations() const { return iterations_; }
    /// Calls of the valid-state sampler's sample() and how many of them failed.
    std::size_t samplerCalls() const { return samplerCalls_; }
    std::size_t samplerFailures() const { return samplerFailures_; }
    std::size_t treeSize() const { return nn_ ? nn_->size() : 0; }

private:
    struct Motion {
        ompl::base::State* state{nullptr};
        Motion* parent{nullptr};
    };
    void freeMemory();
    void configureSampler();

    ValidSamplerKind kind_;
    double range_{0.0};
    double goalBias_{0.05};
    double stddev_{0.0};
    unsigned int attempts_{100};

    ompl::base::ValidStateSamplerPtr sampler_;
    std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
    Motion* lastGoalMotion_{nullptr};
    std::size_t iterations_{0};
    std::size_t samplerCalls_{0};
    std::size_t samplerFailures_{0};
    ompl::RNG rng_;
};

}  // namespace unbolt::baselines
