#pragma once
// Independent re-validation of a finished path at fine resolution.
#include <functional>
#include <vector>

#include "core/Problem.h"

namespace unbolt {

struct PathCheckResult {
    bool valid = true;                  ///< every checked pose within the penetration tolerance
    long firstInvalidSegment = -1;      ///< index of the first segment with a colliding pose, -1 if none
    double maxDepth = 0.0;              ///< deepest penetration seen along the path
    bool endsInGoal = false;            ///< the last pose satisfies the goal ("disassembled" or the goal pose)
    std::size_t posesChecked = 0;
};

/// Calls visit(pose, segment, t) for the first pose of `path` (segment 0, t 0) and then, per segment
/// i, at sub-steps t = k/n, k = 1..n, with n chosen so that no point of the moving part (radius `radius`
/// about its rotation centre) moves more than `step` between two visits (linear translation, slerp).
void forEachPoseAlong(const std::vector<Pose>& path, double step, double radius,
                      const std::function<void(const Pose&, std::size_t, double)>& visit);

/// The walks' default floor, as a fraction of min(tolerance, motionStep): the largest gap between two measured
/// poses where the bound proves nothing.
inline constexpr double kPathCheckFloor = 0.1;

/// Checks every segment with the problem's tolerance on the convex pieces (the planner's collision model). From
/// each probed pose the walk advances as far as CollisionChecker::contactTravel proves every pose within the
/// tolerance (per pair: signed distance plus the tolerance over the pair's closing rate), and at least `step`
/// of moving-point displacement (<= 0: kPathCheckFloor x min(tolerance, motionStep)); where the proof is shorter
/// than `step` the pose is measured (a corner clipped between two proofs shows as a pose deeper than the
/// tolerance). So a valid result means: every pose provably within the tolerance, except stretches sampled
/// every `step` where each sample is. After the first pose deeper than the tolerance the rest of its segment is
/// sampled in steps from min(tolerance, motionStep) doubling, and the walk ends there: maxDepth is the deepest
/// measured pose up to the end of the first invalid segment (measured where the proof is short).
PathCheckResult checkPath(const ExtractionProblem& problem, const std::vector<Pose>& path, double step = 0.0);

/// The same walk on the ORIGINAL triangle meshes (TriangleChecker::contactTravel: per triangle pair the best
/// separating axis, the vertices' exact rates on the motion and the curvature of a turn), independent of the
/// convex pieces: what a path must also pass to count as solved. Every probed pose is measured.
PathCheckResult checkPathOnTriangles(const ExtractionProblem& problem, const std::vector<Pose>& path,
                                     double step = 0.0);

/// Poses of an OMPL path's states.
std::vector<Pose> posesOf(const ExtractionProblem& problem, const std::vector<ompl::base::State*>& states);

}  // namespace unbolt
