#pragma once
// What makes a found path usable: shortening it with OMPL's PathSimplifier under the problem's own
// (sound) motion validator, its smallest clearance to the fixed parts, and a time-parameterised export.
#include <ompl/base/Goal.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/MotionValidator.h"
#include "core/PathCheck.h"  // forEachPoseAlong
#include "core/Problem.h"

namespace unbolt {

/// Default simplification budget of `plan`, as a fraction of its --time-limit.
constexpr double kSimplifyTimeFraction = 0.1;
/// Rounds of (reduceVertices, shortcutPath, collapseCloseVertices) at most; a round that changes nothing ends it.
constexpr int kSimplifyMaxRounds = 5;

struct SimplifyOptions {
    double timeLimit = 1.0;       ///< seconds; checked between OMPL's simplification passes
    bool smooth = false;          ///< B-spline smoothing at the end (adds states: it subdivides the path)
    std::function<bool()> stop;   ///< optional extra stop (e.g. a collision-check budget); checked with the clock
    /// The validator every new motion (shortcut) must pass; null: si's. `plan` passes one with a stricter
    /// tolerance (see shortcutValidator), so shortcuts keep off the walls the raw path kept off.
    ompl::base::MotionValidatorPtr validator;
};

/// A shortcut may penetrate at most this share of the penetration tolerance (`plan`'s simplification). A
/// shortcut that grazes a flank within the full tolerance is valid, but its replay drags on the contact (an
/// exported nut-bolt soup's simplified path ran 0.76 tolerance into the thread and did not follow).
constexpr double kShortcutDepthShare = 0.05;

/// A motion validator of `problem` whose checker shares its collision structures but accepts at most
/// `depthShare` x problem.tolerance of penetration.
std::shared_ptr<SceneMotionValidator> shortcutValidator(const ExtractionProblem& problem,
                                                        double depthShare = kShortcutDepthShare);

struct SimplifyStats {
    double seconds = 0.0;
    int rounds = 0;               ///< rounds of shortening passes run
    std::string stoppedBy;        ///< "converged", "time" or "budget"
    bool truncated = false;       ///< the path was cut at its first state in the goal
};

/// Shortens `path` in place: first cuts it at its first pose in `goal` (sampled at the space's validity
/// resolution; skipped when `goal` is null), then rounds of OMPL's reduceVertices, shortcutPath and
/// collapseCloseVertices until a round changes nothing, the budget ends or kSimplifyMaxRounds; then, if
/// asked, B-spline smoothing. Every new motion is checked by si's motion validator; the first state and
/// the end state (after the cut) are kept. The caller re-validates the result (simplification is not a proof).
SimplifyStats simplifyPath(const ompl::base::SpaceInformationPtr& si, const ompl::base::GoalPtr& goal,
                           ompl::geometric::PathGeometric& path, const SimplifyOptions& options);


/// The smallest distance to the fixed parts along a path, and where it occurs.
struct ClearanceResult {
    double minimum = 0.0;         ///< scene units; negative: penetrating (within the tolerance)
    std::size_t segment = 0;      ///< segment index of the pose (0 for a one-pose path)
    double t = 0.0;               ///< parameter in [0, 1] along that segment
    Pose pose;
    std::size_t posesSampled = 0;
    bool bounded = false;         ///< nothing came closer than `searchRadius`: minimum is that radius, a lower bound
};

/// Samples `path` every `step` (<= 0: the final check's step, min(tolerance, motion step)) with
/// CollisionChecker::signedDistance, each query limited to the smallest distance seen so far (at most
/// `searchRadius`, <= 0: 0.1 L), so far-away samples cost little.
ClearanceResult minimumClearance(const ExtractionProblem& problem, const std::vector<Pose>& path, double step = 0.0,
                                 double searchRadius = 0.0);

/// Default --speed of `plan --export-trajectory`, as a fraction of L per second.
constexpr double kTrajectorySpeedFraction = 0.1;
/// Default --trajectory-step, as a fraction of L.
constexpr double kTrajectoryStepFraction = 0.01;

/// The path at constant speed `speed` (scene units/s) as CSV: t, x, y, z, [qx, qy, qz, qw,] vx, vy, vz,
/// [wx, wy, wz (rad/s)], one row every `step` at most. A segment takes (translation + radius x angle) /
/// speed, so no point of the moving part moves faster than `speed`. The velocity of a row is that of the
/// segment it starts (the last row: zero). Throws InputError for a non-positive speed or step.
std::string trajectoryCsv(const std::vector<Pose>& path, bool rotation, double radius, double speed, double step);

/// Sum of the translation lengths of the path's segments.
double translationLength(const std::vector<Pose>& path);

}  // namespace unbolt
