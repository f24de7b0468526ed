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
#include "planners/mabrrt/Extension.h"
#include "planners/mabrrt/LocalScale.h"
#include "planners/mabrrt/PhaseBudget.h"
#include "planners/mabrrt/Stats.h"

namespace unbolt::planners {

/// Scale-invariant MAB-RRT (Alg. 3 of the paper) as an OMPL geometric planner: the paper's core plus an ordered
/// list of extensions (planners/mabrrt/Extension.h), each switched by its parameters.
///
/// The core (all that mabrrt-paper builds, MabRrtParams::paper()): on the first solve(), the grow-shrink scale
/// search around the first start (Alg. 1); its valid samples join the tree as children of the start; PCA of
/// them gives the escape axis. Then an RRT whose sample comes, each iteration, from the arm a sliding-window
/// UCB bandit picks: 0 uniform (the space's StateSampler, whole space), 1 pc-positive and 2 pc-negative
/// (Alg. 2 cylinders along +axis / -axis in the arms' view, other components = the anchor's). Every length
/// default is a fraction of the scene scale L. Where the paper is open, a parameter decides (docs/parameters.md):
/// scene_scale, range, delta, the cylinder radius, burn_in_min_samples, pca_isotropy_ratio, rstar_from_tree,
/// rstar_shrink_after, goal_bias. No approximate solutions: a run that does not reach the goal returns TIMEOUT.
/// A scale search cut short by the termination condition is discarded; the next solve() starts it again.
/// Spaces without an R^N translation subspace: only the uniform arm (plain RRT).
///
/// The extensions, in the order they run (MabRrtExtensions.cpp):
/// - phases before Alg. 1 (axis_probes, probe frame not PCA), until one reaches the goal: the turn scan
///   (MabRrtTurnScan.cpp), the axis probes along the probe frame (the registry's face-normal directions, else a
///   random frame) with slides, turn probes and pivot slides (MabRrtProbes.cpp), the tilt scan, the screw walks
///   the scan left due;
/// - phases after Alg. 1: the axis probes (probe frame PCA), the screw probe and the screw walks (SE(3),
///   MabRrtRotation.cpp, MabRrtScrew.cpp);
/// - arms 3 / 4 (connect_arms): a straight probe along +axis / -axis from the arm's head, sliding along contacts,
///   re-anchoring where it is blocked at once (reanchor; MabRrtConnect.cpp); arm 5 (rotation_arm, SE(3)): a turn
///   of a random tree node by up to w* (MabRrtRotation.cpp).
class MabRrt : public ompl::base::Planner {
    using Context = mabrrt::Context;

public:
    enum Arm : int {
        kUniform = 0,
        kPcPositive = 1,
        kPcNegative = 2,
        kConnectPositive = 3,
        kConnectNegative = 4,
        kRotate = 5  ///< the rotation-only arm (its vertices are tagged kTagRotate)
    };
    /// Arms at most: the core's 3, the two connect arms, the rotation arm and the two local arms.
    static constexpr std::size_t kArms = 8;
    /// The first arm index of an extension arm (the core's are 0, 1, 2).
    static constexpr int kFirstExtensionArm = 3;
    /// PlannerData vertex tags: the arm that added the vertex, or these.
    static constexpr int kTagBurnIn = 5;  ///< scale-search sample (a child of the start)
    static constexpr int kTagStart = 6;
    static constexpr int kTagAxisProbe = 7;  ///< a probe's leg, a turn, a scan's pull or a screw step (phases, end probes)
    static constexpr int kTagReanchor = 8;   ///< sample of a re-anchoring batch (a child of the new anchor)
    static constexpr int kTagRotate = 9;     ///< added by the rotation arm
    static constexpr int kTagLocal = 10;     ///< a local scale search's sample or a local arm's node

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
    double sceneScaleInUse() const { return sceneScaleUsed_; }
    bool initialised() const { return core_.initialised; }
    double rStar() const { return core_.rStar; }
    /// True when the arms move in translation and rotation (rotation on, space with SO(3)).
    bool rotationInUse() const { return view_.mode() == DisplacementView::Mode::Full; }
    /// The angular radius w* of the scale search (0 without rotation).
    double angularRadius() const { return core_.angularResult.radius; }
    const ScaleSearchResult& angularSearchResult() const { return core_.angularResult; }
    /// rho = r* / w*: length per radian of the displacement the PCA runs over (1 without rotation).
    double rotationScale() const { return view_.rotationScale(); }
    double cylinderRadius() const { return core_.pca ? core_.pca->radius() : 0.0; }
    Eigen::VectorXd axis() const;
    const ScaleSearchResult& scaleSearchResult() const { return core_.scaleResult; }
    const MabRrtTrace& trace() const { return core_.trace; }
    const SlidingWindowUcb& bandit() const { return bandit_; }
    std::size_t iterations() const { return core_.iterations; }
    /// checkMotion calls made by this planner (scale search included) since clear().
    std::size_t motionChecks() const { return counters_.motionChecks; }
    std::size_t treeSize() const { return motions_.size(); }
    const Stats& stats() const { return counters_.stats; }
    /// Arms in use: the core's 3, with connect_arms 5, with the rotation arm too (SE(3)) 6.
    std::size_t armCount() const { return armCount_; }
    /// The extensions setup() plugged in, in order: the phases, then "arm: ..." for the extension arms. Empty for
    /// mabrrt-paper.
    std::vector<std::string> extensionNames() const;
    /// The local scale searches and arms (local_stall; planners/mabrrt/LocalScale.cpp).
    mabrrt::LocalScaleStats localScaleStats() const;
    /// Where the phases before the RRT loop ended (since clear()): time and checks, slots cut by their share.
    const mabrrt::PhaseBudgetStats& phaseBudgetStats() const { return budgetStats_; }
    /// The clock the phase budget reads (seconds; default the steady clock): tests give a clock of their own.
    void setPhaseClock(mabrrt::PhaseBudget::Clock clock) { phaseClock_ = std::move(clock); }
    const std::array<std::size_t, kArms>& armPulls() const { return core_.armPulls; }
    const std::array<std::size_t, kArms>& armValid() const { return core_.armValid; }

private:
    struct Motion {
        ompl::base::State* state{nullptr};
        Motion* parent{nullptr};
        int tag{0};
    };

    class ProbeRun;  // one probeFrom() call's queue (MabRrtProbes.cpp)
    class MemberPhase;  // the extensions' adapters (MabRrtExtensions.cpp)
    class ConnectArm;   // arms 3 and 4 (MabRrtConnect.cpp)
    class RotationArm;  // arm 5 (MabRrtRotation.cpp)
    std::unique_ptr<mabrrt::Arm> makeConnectArm(int direction);
    std::unique_ptr<mabrrt::Arm> makeRotationArm();
    /// The connect arms' probes start at `node` again (the anchor: after Alg. 1, after re-anchoring).
    void restartConnectArms(Motion* node);
    class LocalScale;    // stall detection, local scale searches and axes (planners/mabrrt/LocalScale.cpp)
    class LocalAxisArm;  // the two local arms
    /// Appends the two local arms (local_stall).
    void addLocalArms();
    /// After each loop iteration: where the frontier stalls, a local scale search.
    void observeLocal(const Context& ctx);
    class ScrewWalker;  // one screwWalks() call's walks (MabRrtScrew.cpp)
    class TurnReach;    // the turn scan's reach and angular play (MabRrtTurnScan.cpp)
    class ScanPullRun;  // one scanPulls() call (MabRrtTurnScan.cpp)
    /// Probes in a row from the end of a connect probe, a turn, a pull or a walk: turn (or move), then pull.
    static constexpr unsigned int kEndProbeDepth = 2;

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

    Motion* addMotion(const ompl::base::State* state, Motion* parent, int tag);
    bool initialise(const Context& ctx);
    /// Rotation in use: the angular search and the joint batches after Alg. 1 (false if interrupted).
    bool searchRotation(const Context& ctx);
    /// Re-anchors axis and cylinders at `node`, reached moving along `incoming`; false if no sample
    /// ahead is valid (the anchor is kept).
    bool reanchorAt(const Context& ctx, Motion* node, const Eigen::VectorXd& incoming);
    /// The axis probes (breadth first); true if one reached the goal.
    bool probeAxes(const Context& ctx);
    /// SE(3): turns from the start about the rotation part of the screw axis (sliding), probes on from each end.
    void screwProbes(const Context& ctx);
    /// SE(3): helices from the start about the candidate axes (screw_walk), interleaved; probes on from the end
    /// of the longest one if none reached the goal. `axes` empty: the probe frame's and the screw axis's turn,
    /// offsets spaced by screw_walk_resolution x r*; else those axes, offsets spaced by `spacing`.
    void screwWalks(const Context& ctx, const std::vector<Eigen::Vector3d>& axes = {},
                    double spacing = 0.0);
    /// SE(3), turn_scan: free turns from the start scanned for the angle a pull along their axis needs, then
    /// turned and pulled (MabRrtRotation.cpp); true if that reached the goal. The screw walks it finds due
    /// run at once, or with turn_scan_walks_last are left in ext_.scanWalkAxes for runScanWalks().
    bool scanStartTurns(const Context& ctx);
    /// turn_scan_tilt_first: the rest of the scan about the axes that turn but not freely both ways, after the
    /// axis probes (scanStartTurns scanned their first spacings); true if it reached the goal.
    bool scanTilts(const Context& ctx);
    /// The turn scan's pulls about the given start turn axes (indices into the given directions): the angle a
    /// pull along the axis needs, turned there and pulled; true if that reached the goal (MabRrtRotation.cpp).
    /// Round: the multiples of turn_scan_round, both ways; Spacing: spacings `from` to `to`, both ways, then the
    /// screw walks due.
    enum class ScanPass { Round, Spacing };
    bool scanPulls(const Context& ctx, const std::vector<Eigen::Index>& axes,
                   ScanPass pass, int from = 1, int to = std::numeric_limits<int>::max());
    /// The start turned by the rotation vector `turn` (turnView's, relative to the start) is valid (in `scratch`).
    bool turnedValidAt(const Context& ctx, const DisplacementView& turnView, ompl::base::State* scratch, const Eigen::VectorXd& turn);
    /// The screw walks scanStartTurns left due, if any (once).
    void runScanWalks(const Context& ctx);
    /// Breadth-first probes from `start`: translations along the frame (sliding), in SE(3) also turns about
    /// each translation leg's direction; at most `budget` probes, `depthLimit` in a row.
    void probeFrom(const Context& ctx, Motion* start, std::size_t budget,
                   unsigned int depthLimit);
    /// Straight motion from `from` along unit `dir` to the translation bounds; the end reached (the last
    /// valid state when blocked) goes to `reached`; returns the distance travelled.
    /// `backoff` (length): a blocked probe's end is moved back by that much (at most half the travel);
    /// `refineFrom`: a blocked probe creeps on to the contact (probe_refine) only if it travelled this far.
    /// `contact` (optional): receives the refined end before the backoff (where the part touches); `clear`
    /// (optional): whether the motion reached the bounds unblocked.
    double probe(const Context& ctx, const Motion* from, const Eigen::VectorXd& dir, ompl::base::State* target, ompl::base::State* reached,
                 double backoff = 0.0, double refineFrom = 0.0, ompl::base::State* contact = nullptr,
                 bool* clear = nullptr);
    /// A probe along `dir` from `from` that slides on along the contact's tangent up to `slides` times; every
    /// leg's end joins the tree (tag). Returns the last node (`from` if none moved), *travel its translation
    /// distance from `from`, *finalDir the last leg's direction.
    /// `deferBelow` > 0: a first leg blocked before this travel returns at once (`from`, no creep, no slide) and
    /// sets *deferred (the caller slides it later, if still needed).
    /// `gains` (optional): asked after each slide leg whether it gained enough (from where the last one ended,
    /// to the leg's end); the slides stop at the first that did not.
    using SlideGain = std::function<bool(const Motion* from, const Motion* to)>;
    Motion* slideProbe(const Context& ctx, Motion* from, const Eigen::VectorXd& dir, int tag, unsigned int slides, double backoff,
                       double refineFrom, double* travel, Eigen::VectorXd* finalDir = nullptr, double deferBelow = 0.0,
                       bool* deferred = nullptr, const SlideGain& gains = {});
    /// Tangent at a contact met moving along unit `dir`: short test motions sideways find the side of the
    /// wall (u), then the smallest angle away from it that is free (bisection). False: head-on or wedged.
    /// `wallSide` (optional): receives u, the unit direction into the wall.
    bool slideDirection(const Context& ctx, const ompl::base::State* contact, const Eigen::VectorXd& dir, Eigen::VectorXd* out,
                        Eigen::VectorXd* wallSide = nullptr);
    /// A test motion of `length` from `from` along unit `dir` (translation only) is free.
    bool shortMotionFree(const Context& ctx, const ompl::base::State* from, const Eigen::VectorXd& dir, double length);
    /// The axis probes' frame (columns): world axes, a random frame or the scale search's principal axes.
    Eigen::MatrixXd probeFrameMatrix(unsigned int dimension);
    /// Length per radian of a turn: turn_radius, else rho once the scale search has found it, else L / 4.
    double turnRadius() const {
        if (p_.turnRadius > 0.0) return p_.turnRadius;
        return core_.angularResult.radius > 0.0 ? view_.rotationScale() : kTurnRadiusFraction * sceneScaleOrExtent();
    }
    /// L before the scale search has fixed it (scene_scale, else the largest side of the bounds).
    double sceneScaleOrExtent() const;
    /// Length of a contact: contact_length, else 1e-4 L.
    double contactLengthInUse() const {
        return p_.contactLength > 0.0 ? p_.contactLength : kContactFraction * sceneScaleOrExtent();
    }
    /// turn_radius 0, before the scale search: a part of size L turns about its centre, its points at most about
    /// L / 4 from it on the parts these scenes hold (the registry gives the moving part's radius instead).
    static constexpr double kTurnRadiusFraction = 0.25;
    /// contact_length 0: 1e-4 L, the order of the default penetration tolerance (1e-3 L) over ten.
    static constexpr double kContactFraction = 1e-4;
    /// How far a probe leg's node (translation or turn) stays short of its contact (length): axis_probe_backoff
    /// x L, at least axis_probe_backoff_contacts contact lengths, and in SE(3) at least se3_probe_clearance.
    double probeBackoff() const {
        const double contacts = std::max(p_.backoffContacts, rotationPossible_ ? p_.se3ProbeClearance : 0.0);
        return std::max(p_.axisProbeBackoff * sceneScaleOrExtent(), contacts * contactLengthInUse());
    }
    /// True if the motion's state satisfies the goal (and records it as the solution).
    bool checkGoal(Motion* motion);
    void freeMemory();

    MabRrtParams p_;
    DisplacementView view_;       // what the arms sample in: translation, or translation + rho x rotation
    DisplacementView probeView_;  // the axis probes': translation only
    Eigen::MatrixXd givenDirections_;  // setProbeDirections(), one unit direction per column
    bool rotationPossible_{false};     // rotation on and the space has SO(3)
    std::vector<std::unique_ptr<mabrrt::Phase>> phases_;  // in the order they run
    std::vector<std::unique_ptr<mabrrt::Arm>> arms_;      // bandit arms kFirstExtensionArm, ...
    std::array<ConnectArm*, 2> connect_{};                 // of them, the connect arms (+, -), if any
    std::shared_ptr<LocalScale> local_;                    // the local arms' search state, if any
    std::size_t armCount_{3};
    SlidingWindowUcb bandit_;
    ompl::RNG rng_;

    // --- the tree (freeMemory() empties it) ---
    ompl::base::StateSamplerPtr sampler_;
    std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
    std::vector<Motion*> motions_;  // insertion order
    Motion* root_{nullptr};
    Motion* goalMotion_{nullptr};
    ompl::base::GoalSampleableRegion* goalSampler_{nullptr};  // the goal, if it samples (goal_bias)
    ompl::base::State* slideTest_{nullptr};                   // scratch state of slideDirection / shortMotionFree
    double sceneScaleUsed_{0.0};  // L, rmin and rmax of the last scale search
    double rmin_{0.0};
    double rmax_{0.0};

    /// The core's search state (Alg. 1-3), reset as a whole by clear().
    struct CoreState {
        std::unique_ptr<ScaleSearch> search;
        ScaleSearchResult scaleResult;
        ScaleSearchResult angularResult;
        double jointRadius{0.0};                   // r* of the joint search (SE(3))
        std::vector<Eigen::VectorXd> jointPoints;  // valid joint (translation + rotation) burn-in samples
        std::unique_ptr<PcaCylinderSampler> pca;
        Eigen::VectorXd startTranslation;
        Motion* anchor{nullptr};  // cylinders and probes start here (the start until re-anchored)
        Eigen::VectorXd anchorTranslation;
        double rStar{0.0};
        bool initialised{false};
        bool ranBefore{false};  // the phases before Alg. 1 ran (once after clear())
        bool ranAfter{false};
        std::size_t cylinderMisses{0};  // invalid cylinder samples in a row
        std::size_t iterations{0};
        std::array<std::size_t, kArms> armPulls{};
        std::array<std::size_t, kArms> armValid{};
        MabRrtTrace trace;
    };
    /// The pulls from the start along a start turn axis, both senses (the scan's passes share them).
    struct ScanPulls {
        struct Pull {
            Eigen::VectorXd dir;
            double depth;  // where the part is tested along dir: just past the contact
        };
        bool probed{false};
        bool open{false};         // a pull along the axis is free: taken (no scan, no walk)
        int attempts{0};          // turns and pulls from scan hits so far
        std::vector<Pull> pulls;  // the blocked ones
    };
    /// The extensions' search state, reset as a whole by clear().
    struct ExtensionState {
        Eigen::MatrixXd frame;                      // the probes' frame (drawn once): one direction per column
        std::vector<Eigen::Vector3d> scanWalkAxes;  // turn_scan_walks_last: the scan's screw walks, still due
        double scanWalkSpacing{0.0};
        std::vector<std::array<double, 2>> scanReach;  // the turn scan's reach about each start turn axis, + and -
        double scanPlay{0.0};                          // the turn scan's angular play (its spacing)
        std::vector<Eigen::Index> scanTilts;           // turn_scan_tilt_first: start turn axes still to scan
        std::vector<ScanPulls> scanPulls;              // by start turn axis
    };
    CoreState core_;
    ExtensionState ext_;
    mabrrt::Counters counters_;
    mabrrt::PhaseBudgetStats budgetStats_;
    mabrrt::PhaseBudget::Clock phaseClock_;
    /// r* of the scale search the arms use: the joint one in SE(3), else Alg. 1's.
    double baseRadius() const { return rotationInUse() ? core_.jointRadius : core_.scaleResult.radius; }
};

}  // namespace unbolt::planners
