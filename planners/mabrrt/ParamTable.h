#pragma once
// The one table of MabRrt's parameters. Each row describes a parameter once:
//   X(type, "ompl_name", Accessor, field, mabrrt default, mabrrt-paper value, range, group, "one line of doc")
// and everything else is generated from it: each block's parameter struct (mabrrt::CoreParams,
// mabrrt::ConnectParams, ...) and their defaults, MabRrtParams composed of them, MabRrtParams::paper()
// (every value of the paper's column, a whitelist: nothing is inherited from mabrrt's), the planner's
// setAccessor / getAccessor pairs, the declareParam calls (OMPL's name and range suggestion), the range check
// of setup() and docs/parameters.md (planners/mabrrt/Params.cpp).
//
// Lengths marked "x L" are fractions of the scene scale L (largest side of the translation bounds, or
// scene_scale), so a scene in metres and one in millimetres plan the same way. Ranges: ParamRange::closed(a, b)
// is [a, b], atLeast(a) is [a, inf), above(a) is (a, inf).
#include <cmath>

#include "planners/ScaleSearch.h"
#include "planners/SlidingWindowUcb.h"

namespace unbolt::planners {

/// A parameter's valid values: [lo, hi], or (lo, hi] with lowerOpen.
struct ParamRange {
    double lo;
    double hi;
    bool lowerOpen;
    static constexpr ParamRange closed(double a, double b) { return {a, b, false}; }
    static constexpr ParamRange atLeast(double a) { return {a, HUGE_VAL, false}; }
    static constexpr ParamRange above(double a) { return {a, HUGE_VAL, true}; }
    static constexpr ParamRange flag() { return {0.0, 1.0, false}; }
    bool contains(double v) const { return (lowerOpen ? v > lo : v >= lo) && v <= hi; }
};

/// pi / 12 (15 deg): MateVec-TRRT's turn step, and the round angles designed parts turn by (45, 90 deg).
namespace mabrrt {
constexpr double kTwelfthTurn = 0.2617993877991494;
constexpr double kPi = 3.14159265358979323846;
}  // namespace mabrrt

}  // namespace unbolt::planners

// clang-format off
#define UNBOLT_MABRRT_CORE_PARAMS(X)                                                                                     \
    /* --- the paper: Alg. 1, the scale search --- */                                                                   \
    X(double, "fibo_jitter", FiboJitter, fiboJitter, ScaleSearchParams{}.fiboJitter, ScaleSearchParams{}.fiboJitter,  \
      ParamRange::closed(0.0, mabrrt::kPi), "scale search", "jitter of the batches' Fibonacci lattice (radians)")            \
    X(double, "r0_fraction", R0Fraction, r0Fraction, 0.1, 0.1, ParamRange::above(0.0), "scale search",                    \
      "first radius of the search, x L (the paper's r0 = 1 on scenes of L = 10)")                                      \
    X(double, "rmin_fraction", RminFraction, rminFraction, 1e-7, 1e-7, ParamRange::above(0.0), "scale search",            \
      "smallest radius, x L (paper: 1e-6 at L = 10); also the floor of a PCA reward's distance")                      \
    X(double, "rmax_fraction", RmaxFraction, rmaxFraction, 2.5, 2.5, ParamRange::above(0.0), "scale search",              \
      "largest radius, x L (paper: 25 at L = 10); r* never grows past it")                                             \
    X(unsigned int, "batch_size", BatchSize, batchSize, ScaleSearchParams{}.batchSize, ScaleSearchParams{}.batchSize,  \
      ParamRange::atLeast(1), "scale search", "samples per batch b")                                                         \
    X(double, "growth", Growth, growth, ScaleSearchParams{}.growth, ScaleSearchParams{}.growth, ParamRange::above(1.0),     \
      "scale search", "too valid: r <- r x growth (e^0.7; the paper's table prints e^-0.7, which would not grow)")     \
    X(double, "shrink", Shrink, shrink, ScaleSearchParams{}.shrink, ScaleSearchParams{}.shrink, ParamRange::above(1.0),     \
      "scale search", "too invalid: r <- r / shrink (e^0.9)")                                                          \
    X(unsigned int, "max_steps", MaxSteps, maxSteps, ScaleSearchParams{}.maxSteps, ScaleSearchParams{}.maxSteps,       \
      ParamRange::atLeast(1), "scale search", "grow/shrink steps S at most")                                                \
    X(double, "alpha_min", AlphaMin, alphaMin, ScaleSearchParams{}.alphaMin, ScaleSearchParams{}.alphaMin,             \
      ParamRange::closed(0.0, 1.0), "scale search", "lower end of the validity band (below alpha_max)")                     \
    X(double, "alpha_max", AlphaMax, alphaMax, ScaleSearchParams{}.alphaMax, ScaleSearchParams{}.alphaMax,             \
      ParamRange::closed(0.0, 1.0), "scale search", "upper end of the validity band")                                        \
    X(unsigned int, "burn_in_min_samples", BurnInMinSamples, burnInMinSamples, 64, 0, ParamRange::atLeast(0),             \
      "scale search", "extra batches at r* until this many valid samples (0 = Alg. 1 exactly; 6 give no stable axis)") \
    /* --- the paper: Alg. 3, the bandit and its rewards --- */                                                         \
    X(unsigned int, "window", Window, window, static_cast<unsigned int>(SlidingWindowUcb::kDefaultWindow),             \
      static_cast<unsigned int>(SlidingWindowUcb::kDefaultWindow), ParamRange::atLeast(1), "bandit",                        \
      "sliding window of the UCB bandit (pulls)")                                                                       \
    X(double, "beta", Beta, beta, SlidingWindowUcb::kDefaultBeta, SlidingWindowUcb::kDefaultBeta, ParamRange::atLeast(0.0), \
      "bandit", "UCB exploration weight (sqrt 2)")                                                                     \
    X(double, "reward_uniform", RewardUniform, rewardUniform, 1e8, 1e8, ParamRange::atLeast(0.0), "bandit",               \
      "c_u: a valid uniform sample earns c_u x its distance from the start / L")                                     \
    X(double, "reward_pca", RewardPca, rewardPca, 5.0, 5.0, ParamRange::atLeast(0.0), "bandit",                           \
      "c_s: a valid cylinder sample earns c_s / (its distance from the anchor / L)")                                   \
    /* --- the paper: Alg. 2, the PCA cylinders --- */                                                                  \
    X(double, "delta", Delta, delta, 1.0, 1.0, ParamRange::atLeast(0.0), "cylinders",                                      \
      "cylinder extension h_ext = delta x r* (the paper gives no value)")                                             \
    X(double, "cylinder_radius_quantile", CylinderRadiusQuantile, radiusQuantile, 0.9, 0.9, ParamRange::closed(0.0, 1.0),   \
      "cylinders", "cylinder radius R: this quantile of the valid samples' distances from the axis")                  \
    X(double, "cylinder_radius_floor", CylinderRadiusFloor, radiusFloor, 0.05, 0.05, ParamRange::atLeast(0.0),            \
      "cylinders", "R at least this x r* of the scale search")                                                         \
    X(double, "pca_isotropy_ratio", PcaIsotropyRatio, isotropyRatio, 1.5, 1.0, ParamRange::atLeast(1.0), "cylinders",       \
      "a valid cloud more isotropic than this eigenvalue ratio uses its mean offset as the axis (1 = off, the paper)")  \
    X(bool, "rstar_from_tree", RStarFromTree, rStarFromTree, true, false, ParamRange::flag(), "cylinders",                \
      "r* grows to the axial height of the node added (off: to the sample's height, the paper)")                     \
    X(unsigned int, "rstar_shrink_after", RStarShrinkAfter, rStarShrinkAfter, 64, 0, ParamRange::atLeast(0), "cylinders",   \
      "this many invalid cylinder samples in a row divide r* by shrink (not below the search's r*); 0 = never")       \
    /* --- the RRT around the arms --- */                                                                               \
    X(double, "range", Range, range, 0.0, 0.0, ParamRange::atLeast(0.0), "rrt",                                             \
      "steering distance (0 = OMPL's RRT default, 0.2 x the space's maximum extent)")                                  \
    X(double, "goal_bias", GoalBias, goalBias, 0.0, 0.0, ParamRange::closed(0.0, 1.0), "rrt",                              \
      "the uniform arm draws a goal sample with this probability (the paper has none)")                                \
    X(double, "scene_scale", SceneScale, sceneScale, 0.0, 0.0, ParamRange::atLeast(0.0), "rrt",                            \
      "L (absolute); 0 = the largest side of the translation bounds")                                                  \
    X(bool, "trace", Trace, trace, false, false, ParamRange::flag(), "rrt",                                                \
      "record every iteration (arm, validity, reward, UCB scores, r*, axis) for the bandit-dynamics figure")

#define UNBOLT_MABRRT_CONNECT_PARAMS(X)                                                                                 \
    /* --- extension: connect arms --- */                                                                               \
    X(bool, "connect_arms", ConnectArms, connectArms, true, false, ParamRange::flag(), "connect arms",                      \
      "two arms probing in one straight motion along +axis / -axis from their head until blocked")                    \
    X(bool, "connect_first", ConnectFirst, connectFirst, true, false, ParamRange::flag(), "connect arms",                   \
      "pull each connect arm once before the bandit decides")                                                          \
    X(double, "reward_connect", RewardConnect, rewardConnect, 1e8, 1e8, ParamRange::atLeast(0.0), "connect arms",          \
      "a connect probe earns this x its travel / L")                                                                   \
    X(double, "connect_min_progress", ConnectMinProgress, minProgressFraction, 0.5, 0.5, ParamRange::atLeast(0.0),         \
      "connect arms", "a connect probe shorter than this x r* counts as blocked (the arm dies until the axis moves)")  \
    X(bool, "connect_slides", ConnectSlides, connectSlides, true, false, ParamRange::flag(), "connect arms",               \
      "connect probes slide along contacts as the axis probes do (translation only)")                                 \
    X(unsigned int, "connect_end_probes", ConnectEndProbes, connectEndProbes, 12, 0, ParamRange::atLeast(0),               \
      "connect arms", "in SE(3), probes (turn, then pull) from the end of a connect probe that moved; 0 = none")

#define UNBOLT_MABRRT_REANCHOR_PARAMS(X)                                                                                \
    /* --- extension: re-anchoring --- */                                                                               \
    X(bool, "reanchor", Reanchor, reanchor, false, false, ParamRange::flag(), "re-anchoring",                              \
      "a connect probe blocked at once after its head moved re-anchors axis and cylinders there")                      \
    X(double, "reanchor_backward_cos", ReanchorBackwardCos, backwardCos, -0.5, -0.5, ParamRange::closed(-1.0, 1.0),       \
      "re-anchoring", "re-anchoring drops samples whose cosine with the incoming probe is below this")                \
    X(unsigned int, "reanchor_batches", ReanchorBatches, reanchorBatches, 2, 2, ParamRange::atLeast(1), "re-anchoring",    \
      "sphere batches at r* drawn per re-anchoring, at most")

#define UNBOLT_MABRRT_PROBE_PARAMS(X)                                                                                   \
    /* --- extension: axis probes (before Alg. 1) --- */                                                                \
    X(bool, "axis_probes", AxisProbes, axisProbes, true, false, ParamRange::flag(), "axis probes",                         \
      "straight probes along the probe frame from the start and, breadth first, from where each stopped")             \
    X(unsigned int, "axis_probe_depth", AxisProbeDepth, axisProbeDepth, 6, 6, ParamRange::atLeast(1), "axis probes",       \
      "probes in a row (bends) at most")                                                                                \
    X(unsigned int, "axis_probe_budget", AxisProbeBudget, axisProbeBudget, 96, 96, ParamRange::atLeast(0), "axis probes",  \
      "probes in all, at most")                                                                                         \
    X(double, "axis_probe_min_travel", AxisProbeMinTravel, axisProbeMinFraction, 0.02, 0.02, ParamRange::atLeast(0.0),     \
      "axis probes", "a shorter probe (x L) is no new node: play inside the clearance does not branch the search")    \
    X(unsigned int, "axis_probe_frame", AxisProbeFrame, probeFrame, 3, 3, ParamRange::closed(0, 3), "axis probes",          \
      "the probes' directions: 0 world axes, 1 a random frame, 2 the scale search's principal axes (after Alg. 1), "  \
      "3 setProbeDirections() (the registry: the scene's face-normal axes; none given: as 1)")                         \
    X(double, "axis_probe_backoff", AxisProbeBackoff, axisProbeBackoff, 1e-4, 1e-4, ParamRange::atLeast(0.0),              \
      "axis probes", "a blocked probe's node is this x L short of where it stopped")                                  \
    X(double, "axis_probe_backoff_contacts", AxisProbeBackoffContacts, backoffContacts, 2.0, 0.0, ParamRange::atLeast(0.0), \
      "axis probes", "... and at least this many contact lengths (a node inside a contact makes the next leg crawl)")  \
    X(bool, "axis_probe_slides_last", AxisProbeSlidesLast, slidesLast, true, false, ParamRange::flag(), "axis probes",     \
      "from each node, every straight probe first; the slides of those blocked at once only after")                  \
    X(bool, "axis_probe_nearer_first", AxisProbeNearerFirst, nearerFirst, true, false, ParamRange::flag(), "axis probes",  \
      "of an axis's two senses, the one with less room to the state bounds first (off: + first)")                    \
    X(double, "probe_refine", ProbeRefine, probeRefine, 1e-4, 1e-4, ParamRange::atLeast(0.0), "axis probes",              \
      "a blocked probe creeps on to its contact in doubling steps from this x L, to within it; 0 = off")             \
    X(unsigned int, "probe_refine_bisections", ProbeRefineBisections, refineBisections, 6, 6, ParamRange::atLeast(0),      \
      "axis probes", "then the contact is bisected this many times within probe_refine x L")                          \
    X(double, "contact_length", ContactLength, contactLength, 0.0, 0.0, ParamRange::atLeast(0.0), "axis probes",           \
      "length of a contact (absolute; the registry: the penetration tolerance): slide tests; 0 = 1e-4 L")            \
    /* --- extension: slides along contacts --- */                                                                      \
    X(unsigned int, "probe_slides", ProbeSlides, probeSlides, 16, 0, ParamRange::atLeast(0), "slides",                     \
      "a blocked probe slides on along the contact's tangent up to this many times (0 = stop where blocked)")         \
    X(unsigned int, "slide_bisections", SlideBisections, slideBisections, 8, 8, ParamRange::atLeast(0), "slides",          \
      "bisection steps for the tangent's angle")

#define UNBOLT_MABRRT_ROTATION_PARAMS(X)                                                                                \
    /* --- extension: rotation (a space with SO(3)) --- */                                                              \
    X(bool, "rotation", Rotation, rotation, true, false, ParamRange::flag(), "rotation",                                   \
      "Alg. 1 also finds an angular radius w*; the PCA runs over (translation, rho x rotation vector), rho = r* / w*") \
    X(double, "angular_r0", AngularR0, angularR0, 0.1, 0.1, ParamRange::above(0.0), "rotation",                           \
      "first angular radius of the angular search (radians)")                                                          \
    X(double, "angular_rmin", AngularRmin, angularRmin, 1e-6, 1e-6, ParamRange::above(0.0), "rotation",                   \
      "smallest angular radius (radians)")                                                                              \
    X(double, "angular_rmax", AngularRmax, angularRmax, 3.14159, 3.14159, ParamRange::above(0.0), "rotation",             \
      "largest angular radius (radians, at least angular_rmin)")                                                       \
    X(bool, "rotation_arm", RotationArm, rotationArm, true, false, ParamRange::flag(), "rotation",                         \
      "a sixth arm (with connect_arms) turning a random tree node by a rotation vector of norm <= w*")                \
    X(double, "turn_radius", TurnRadius, turnRadius, 0.0, 0.0, ParamRange::atLeast(0.0), "rotation",                      \
      "how far a turn of 1 rad moves the part (absolute; the registry: the moving part's radius); 0 = rho, L / 4")

#define UNBOLT_MABRRT_TURN_PROBE_PARAMS(X)                                                                              \
    /* --- extension: turn probes and pivot slides (inside the axis probes, SE(3)) --- */                               \
    X(bool, "turn_probes", TurnProbes, turnProbes, true, false, ParamRange::flag(), "turn probes",                         \
      "the axis probes also turn about each translation leg's direction, both ways (push, turn, pull)")              \
    X(double, "turn_probe_min", TurnProbeMin, turnProbeMin, 0.02, 0.02, ParamRange::atLeast(0.0), "turn probes",           \
      "a shorter turn (radians) is no new node; pivot slides must gain this each")                                    \
    X(double, "turn_probe_stop", TurnProbeStop, turnProbeStop, mabrrt::kTwelfthTurn, mabrrt::kTwelfthTurn,            \
      ParamRange::atLeast(0.0), "turn probes", "a free turn leaves a node every this many radians, pulled along its axis; 0 = none") \
    X(unsigned int, "start_turn_axes", StartTurnAxes, startTurnAxes, 8, 8, ParamRange::atLeast(0), "turn probes",          \
      "with given directions, turn probes (and the turn scan, the screw walks) about the first this many")            \
    X(unsigned int, "turn_pivot_slides", TurnPivotSlides, turnPivotSlides, 16, 0, ParamRange::atLeast(0), "turn probes",   \
      "a stopped turn goes on, sliding up to this many times in (translation, turn) while each gains turn_probe_min")  \
    X(bool, "tilt_turns_first", TiltTurnsFirst, tiltTurnsFirst, true, true, ParamRange::flag(), "turn probes",             \
      "from the start, the turns about the axes the turn scan left for later run before the translation probes")     \
    X(double, "se3_probe_clearance", Se3ProbeClearance, se3ProbeClearance, 3.0, 3.0, ParamRange::atLeast(0.0),             \
      "turn probes", "in SE(3), a blocked leg's node backs off at least this x contact_length")

#define UNBOLT_MABRRT_SCREW_PARAMS(X)                                                                                   \
    /* --- extension: screw probe and screw walks (SE(3), after Alg. 1) --- */                                          \
    X(double, "screw_probe_min_share", ScrewProbeMinShare, screwProbeMinShare, 0.5, 0.5, ParamRange::atLeast(0.0),         \
      "screw walks", "a screw axis whose rotation part has at least this norm is probed as a turn from the start (> 1 = never)") \
    X(bool, "screw_walk", ScrewWalk, screwWalk, true, false, ParamRange::flag(), "screw walks",                            \
      "walk helices about candidate axes: turn a step, find the axial offset that is free")                           \
    X(double, "screw_walk_step", ScrewWalkStep, screwWalkStep, 0.08726646259971647, 0.08726646259971647,              \
      ParamRange::above(0.0), "screw walks", "turn per step (radians, 5 deg)")                                              \
    X(double, "screw_walk_max_turn", ScrewWalkMaxTurn, screwWalkMaxTurn, 50.26548245743669, 50.26548245743669,        \
      ParamRange::atLeast(0.0), "screw walks", "a walk stops after this much turn (radians, 8 turns)")                      \
    X(unsigned int, "screw_walk_search", ScrewWalkSearch, screwWalkSearch, 12, 12, ParamRange::atLeast(0), "screw walks",   \
      "axial offsets tried each way per blocked step")                                                                  \
    X(double, "screw_walk_resolution", ScrewWalkResolution, screwWalkResolution, 0.25, 0.25, ParamRange::atLeast(0.0),     \
      "screw walks", "the offsets' spacing, x r* of the translation scale search (or x the turn scan's axial play)") \
    X(bool, "screw_walk_centre", ScrewWalkCentre, screwWalkCentre, true, true, ParamRange::flag(), "screw walks",          \
      "a corrected or grazing step goes to the middle of its free offsets (clearance for the replay)")

#define UNBOLT_MABRRT_TURN_SCAN_PARAMS(X)                                                                               \
    /* --- extension: the turn scan (SE(3), given directions, before the axis probes) --- */                            \
    X(bool, "turn_scan", TurnScan, turnScan, true, false, ParamRange::flag(), "turn scan",                                 \
      "scan the free turns from the start for the angle where a pull along their axis gets past its contact")        \
    X(bool, "turn_scan_walks_last", WalksAfterProbes, walksAfterProbes, true, true, ParamRange::flag(), "turn scan",        \
      "the screw walks the scan finds due run after the axis probes (off: at once, before them)")                     \
    X(unsigned int, "turn_scan_tilt_first", TiltScanFirst, tiltScanFirst, 0, 0, ParamRange::atLeast(0), "turn scan",        \
      "about an axis turning one way only (a tilt), this many spacings are scanned before the axis probes")         \
    X(double, "turn_scan_round", ScanRoundAngle, scanRoundAngle, mabrrt::kTwelfthTurn, 0.0, ParamRange::atLeast(0.0),      \
      "turn scan", "the scan first tries the multiples of this angle (radians), then every spacing; 0 = off")

// The whole table, in this order (docs/parameters.md, declareParam): the core's rows, then each extension's.
#define UNBOLT_MABRRT_BUDGET_PARAMS(X)                                                                                  \
    /* --- the phase budget: the phases before the RRT loop in a share of the run (planners/mabrrt/PhaseBudget.h) --- */ \
    X(double, "time_limit", TimeLimit, timeLimit, 0.0, 0.0, ParamRange::atLeast(0.0), "phase budget",                     \
      "the run's time limit (s) phase_share is of; the registry sets it from the run's; 0 = not known (phase_checks)") \
    X(double, "phase_share", PhaseShare, phaseShare, 0.1, 0.0, ParamRange::closed(0.0, 1.0), "phase budget",               \
      "the phases and the scale search before the loop use at most this share of time_limit, one slot each; 0 = no budget") \
    X(unsigned int, "phase_checks", PhaseChecks, phaseChecks, 20000, 0, ParamRange::atLeast(0), "phase budget",            \
      "without time_limit: the phases before the loop make at most this many motion checks and state tests; 0 = no limit") \
    X(unsigned int, "phase_min_checks", PhaseMinChecks, phaseMinChecks, 5000, 0, ParamRange::atLeast(0), "phase budget",  \
      "with time_limit: the phases' share is never cut before they made this many motion checks and state tests")
#define UNBOLT_MABRRT_LOCAL_PARAMS(X)                                                                                   \
    /* --- extension: local scale and direction along the tree (planners/mabrrt/ext/LocalScale.h) --- */                   \
    X(unsigned int, "local_stall", LocalStall, localStall, 1000, 0, ParamRange::atLeast(0), "local scale",                 \
      "loop iterations without the tree's reach growing by r*/2 before Alg. 1 and the PCA rerun at the frontier; 0 = off") \
    X(unsigned int, "local_searches", LocalSearches, localSearches, 64, 0, ParamRange::atLeast(0), "local scale",          \
      "local scale searches per clear() at most")                                                                      \
    X(double, "local_share", LocalShare, localShare, 0.5, 0.0, ParamRange::atLeast(0.0), "local scale",                   \
      "a local search starts only while the searches' motion checks are at most this x the rest of the loop's")       \
    X(double, "local_backward_cos", LocalBackwardCos, localBackwardCos, -0.5, -0.5, ParamRange::closed(-1.0, 1.0),        \
      "local scale", "the local PCA leaves out samples whose cosine with the way the tree came is below this")
#define UNBOLT_MABRRT_PARAMS(X)                                                                                 \
    UNBOLT_MABRRT_CORE_PARAMS(X) UNBOLT_MABRRT_BUDGET_PARAMS(X) UNBOLT_MABRRT_CONNECT_PARAMS(X)                   \
    UNBOLT_MABRRT_REANCHOR_PARAMS(X) UNBOLT_MABRRT_PROBE_PARAMS(X) UNBOLT_MABRRT_ROTATION_PARAMS(X)               \
    UNBOLT_MABRRT_TURN_PROBE_PARAMS(X) UNBOLT_MABRRT_SCREW_PARAMS(X) UNBOLT_MABRRT_TURN_SCAN_PARAMS(X)            \
    UNBOLT_MABRRT_LOCAL_PARAMS(X)
// clang-format on
