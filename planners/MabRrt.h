#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

#include "planners/MabRrtParams.h"
#include "planners/MabRrtTrace.h"
#include "planners/PcaCylinderSampler.h"
#include "planners/ScaleSearch.h"
#include "planners/SlidingWindowUcb.h"
#include "planners/SphereSampler.h"
#include "planners/TranslationView.h"
#include "planners/mabrrt/Context.h"
#include "planners/mabrrt/Arm.h"
#include "planners/mabrrt/Core.h"
#include "planners/mabrrt/ext/LocalScale.h"
#include "planners/mabrrt/PhaseBudget.h"
#include "planners/mabrrt/Phase.h"
#include "planners/mabrrt/Stats.h"
#include "planners/mabrrt/Tree.h"

namespace unbolt::planners {

/// Scale-invariant MAB-RRT (Alg. 3 of the paper) as an OMPL geometric planner: the paper's core (mabrrt::Core,
/// planners/mabrrt/Core.h) plus an ordered list of extensions (phases and arms, planners/mabrrt/ext/), each
/// switched by its parameters.
///
/// The core (all that mabrrt-paper builds, MabRrtParams::paper()): on the first solve(), the grow-shrink scale
/// search around the first start (Alg. 1); its valid samples join the tree as children of the start; PCA of
/// them gives the escape axis. Then an RRT whose sample comes, each iteration, from the arm a sliding-window
/// UCB bandit picks: 0 uniform (the space's StateSampler, whole space), 1 pc-positive and 2 pc-negative
/// (Alg. 2 cylinders along +axis / -axis in the arms' view, other components = the anchor's). Every length
/// default is a fraction of the scene scale L. Where the paper is open, a parameter decides (docs/parameters.md):
/// scene_scale, range, delta, the cylinder radius, burn_in_min_samples, pca_isotropy_ratio, rstar_from_tree,
/// rstar_shrink_after, goal_bias. No approximate solutions: a run that does not reach the goal returns TIMEOUT.
/// A scale search cut short by the run's termination condition is discarded; the next solve() starts it again
/// (one cut by its share of the phase budget keeps what it found: planners/mabrrt/PhaseBudget.h).
/// Spaces without an R^N translation subspace: only the uniform arm (plain RRT).
///
/// The extensions, in the order they run (the list: MabRrtExtensions.cpp; each in planners/mabrrt/ext/):
/// - phases before Alg. 1 (axis_probes, probe frame not PCA), until one reaches the goal: the turn scan
///   (TurnScan), the axis probes along the probe frame (the registry's face-normal directions, else a random
///   frame) with slides, turn probes and pivot slides (Probes, AxisProbesPhase), the tilt scan, the screw walks
///   the scan left due;
/// - phases after Alg. 1: the axis probes (probe frame PCA), the screw probe and the screw walks (SE(3),
///   ScrewProbePhase, ScrewWalks);
/// - arms 3 / 4 (connect_arms): a straight probe along +axis / -axis from the arm's head, sliding along contacts,
///   re-anchoring where it is blocked at once (reanchor; ConnectArm, Reanchoring); arm 5 (rotation_arm, SE(3)): a
///   turn of a random tree node by up to w* (RotationArm).
class MabRrt : public ompl::base::Planner {
    using Context = mabrrt::Context;
    using Motion = mabrrt::Motion;

public:
    enum Arm : int {
        kUniform = mabrrt::kUniform,
        kPcPositive = mabrrt::kPcPositive,
        kPcNegative = mabrrt::kPcNegative,
        kConnectPositive = mabrrt::kConnectPositive,
        kConnectNegative = mabrrt::kConnectNegative,
        kRotate = mabrrt::kRotate  ///< the rotation-only arm (its vertices are tagged kTagRotate)
    };
    /// Arms at most: the core's 3, the two connect arms and the rotation arm.
    static constexpr std::size_t kArms = mabrrt::kArms;
    /// The first arm index of an extension arm (the core's are 0, 1, 2).
    static constexpr int kFirstExtensionArm = mabrrt::kFirstExtensionArm;
    /// PlannerData vertex tags: the arm that added the vertex, or these (planners/mabrrt/Tree.h).
    static constexpr int kTagBurnIn = mabrrt::kTagBurnIn;
    static constexpr int kTagStart = mabrrt::kTagStart;
    static constexpr int kTagAxisProbe = mabrrt::kTagAxisProbe;
    static constexpr int kTagReanchor = mabrrt::kTagReanchor;
    static constexpr int kTagRotate = mabrrt::kTagRotate;
    static constexpr int kTagLocal = mabrrt::kTagLocal;

    using Stats = mabrrt::Stats;

    explicit MabRrt(const ompl::base::SpaceInformationPtr& si, const MabRrtParams& params = MabRrtParams(),
                    const std::string& name = "MabRrt");
    ~MabRrt() override;

    using ompl::base::Planner::solve;  // keep solve(double seconds) visible
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    // --- parameters: one row each in planners/mabrrt/ParamTable.h (declareParam, accessors, range checks) ---
    const MabRrtParams& settings() const { return p_; }
#define UNBOLT_MABRRT_ACCESSORS(type, name, accessor, field, value, paperValue, range, group, doc) \
    void set##accessor(type v) { p_.field = v; }                                                  \
    type get##accessor() const { return p_.field; }
    UNBOLT_MABRRT_PARAMS(UNBOLT_MABRRT_ACCESSORS)
#undef UNBOLT_MABRRT_ACCESSORS
    /// Directions for axis_probe_frame 3, in the translation subspace (2 or 3 coordinates; each is probed both
    /// ways, so d and -d are one axis), most promising first; others' dimension is ignored. Frame-free: they
    /// come from the problem (e.g. the parts' face normals), so they turn with the scene.
    void setProbeDirections(const std::vector<Eigen::VectorXd>& directions);

    // --- state of the search, for diagnostics, plots and tests ---
    /// L actually used (after the automatic default).
    double sceneScaleInUse() const { return core_.sceneScaleUsed; }
    bool initialised() const { return core_.initialised; }
    double rStar() const { return core_.rStar; }
    /// True when the arms move in translation and rotation (rotation on, space with SO(3)).
    bool rotationInUse() const { return core_.rotationInUse(); }
    /// The angular radius w* of the scale search (0 without rotation).
    double angularRadius() const { return core_.angularResult.radius; }
    const ScaleSearchResult& angularSearchResult() const { return core_.angularResult; }
    /// rho = r* / w*: length per radian of the displacement the PCA runs over (1 without rotation).
    double rotationScale() const { return core_.view.rotationScale(); }
    double cylinderRadius() const { return core_.pca ? core_.pca->radius() : 0.0; }
    Eigen::VectorXd axis() const;
    const ScaleSearchResult& scaleSearchResult() const { return core_.scaleResult; }
    const MabRrtTrace& trace() const { return core_.trace; }
    const SlidingWindowUcb& bandit() const { return bandit_; }
    std::size_t iterations() const { return core_.iterations; }
    /// checkMotion calls made by this planner (scale search included) since clear().
    std::size_t motionChecks() const { return counters_.motionChecks; }
    std::size_t treeSize() const { return core_.tree.size(); }
    const Stats& stats() const { return counters_.stats; }
    /// Arms in use: the core's 3, with connect_arms 5, with the rotation arm too (SE(3)) 6, and the two local
    /// arms (local_stall) after those.
    std::size_t armCount() const { return armCount_; }
    /// The extensions setup() plugged in, in order: the phases, then "arm: ..." for the extension arms. Empty for
    /// mabrrt-paper.
    std::vector<std::string> extensionNames() const;
    /// The local scale searches and arms (local_stall; planners/mabrrt/ext/LocalScale.h).
    mabrrt::LocalScaleStats localScaleStats() const { return local_ ? local_->stats() : mabrrt::LocalScaleStats{}; }
    /// Where the phases before the RRT loop ended (since clear()): time and checks, slots cut by their share.
    const mabrrt::PhaseBudgetStats& phaseBudgetStats() const { return budgetStats_; }
    /// The clock the phase budget reads (seconds; default the steady clock): tests give a clock of their own.
    void setPhaseClock(mabrrt::PhaseBudget::Clock clock) { phaseClock_ = std::move(clock); }
    const std::array<std::size_t, kArms>& armPulls() const { return core_.armPulls; }
    const std::array<std::size_t, kArms>& armValid() const { return core_.armValid; }

private:
    /// The ordered list of phases and arms from the parameters (MabRrtExtensions.cpp).
    void buildExtensions();
    /// Runs the phases of `when` once after clear(), in order, until one reaches the goal; true if one did. Each
    /// phase is one slot of `budget` (`slotsLeft` counts the slots still to run and is decremented).
    bool runPhases(const Context& ctx, mabrrt::Phase::When when, mabrrt::PhaseBudget& budget, std::size_t& slotsLeft);
    /// The phases before Alg. 1, Alg. 1, the phases after it, each in its share of the phase budget
    /// (planners/mabrrt/BudgetedPhases.cpp); false if the run's termination condition stopped the scale search.
    bool runPhasesInBudget(const Context& ctx);
    /// The phase budget's limits from time_limit, phase_share and phase_checks.
    mabrrt::PhaseBudget::Limits phaseLimits() const;
    static std::size_t extensionIndex(int arm) { return static_cast<std::size_t>(arm - kFirstExtensionArm); }
    /// The bandit's arm, or the best available other one; an arm pulled first goes first.
    int selectArm();
    /// One pull of a core arm (uniform, PC+, PC-): sample, nearest, steer, check (Alg. 3); returns the reward.
    double pullCoreArm(const Context& ctx, int arm, Motion* rmotion, ompl::base::State* xstate, bool useArms,
                       bool* valid);
    /// The RRT loop (Alg. 3), until the goal or the termination condition.
    void grow(const Context& ctx, bool useArms);
    void logStats() const;

    /// Alg. 1 and the burn-in (Alg. 3 line 2); false if interrupted.
    bool initialise(const Context& ctx);
    /// The burn-in samples join the tree as children of the start and the PCA's samples (Alg. 3 line 2).
    void addBurnIn(const std::vector<Eigen::VectorXd>& burnIn, std::size_t translationOnly);
    /// Rotation in use: the angular search and the joint batches after Alg. 1 (false if interrupted).
    bool searchRotation(const Context& ctx);

    MabRrtParams p_;
    mabrrt::Counters counters_;
    mabrrt::Core core_;  // the tree and what Alg. 1-3 found; the extensions work on it
    std::vector<std::unique_ptr<mabrrt::Phase>> phases_;  // in the order they run
    std::vector<std::unique_ptr<mabrrt::Arm>> arms_;      // bandit arms kFirstExtensionArm, ...
    std::size_t armCount_{3};
    std::shared_ptr<mabrrt::LocalScale> local_;  // the local arms' search (local_stall), if any
    mabrrt::PhaseBudgetStats budgetStats_;
    mabrrt::PhaseBudget::Clock phaseClock_;
    SlidingWindowUcb bandit_;
    ompl::base::StateSamplerPtr sampler_;
    ompl::base::GoalSampleableRegion* goalSampler_{nullptr};  // the goal, if it samples (goal_bias)
};

}  // namespace unbolt::planners
