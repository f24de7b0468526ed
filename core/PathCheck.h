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
    bool endsInGoal = false;            ///< the last pose satisfies the disassembled goal
    std::size_t posesChecked = 0;
};

/// Calls visit(pose, segment, t) for the first pose of `path` (segment 0, t 0) and then, per segment
/// i, at sub-steps t = k/n, k = 1..n, with n chosen so that no point of the moving part (radius `radius`
/// about its rotation centre) moves more than `step` between two visits (linear translation, slerp).
void forEachPoseAlong(const std::vector<Pose>& path, double step, double radius,
                      const std::function<void(const Pose&, std::size_t, double)>& visit);

/// Checks every segment with the problem's tolerance on the convex pieces (the planner's collision model):
/// where the parts are d apart the walk skips d + tolerance of moving-point displacement (nothing in between
/// can be deeper than the tolerance), where they meet it steps by `step` (<= 0 means the penetration
/// tolerance, so a corner clipped between two checks shows).
PathCheckResult checkPath(const ExtractionProblem& problem, const std::vector<Pose>& path, double step = 0.0);

/// The same walk on the ORIGINAL triangle meshes (TriangleChecker, FCL distances), independent of the
/// convex pieces: what a path must also pass to count as solved.
PathCheckResult checkPathOnTriangles(const ExtractionProblem& problem, const std::vector<Pose>& path,
                                     double step = 0.0);

/// Poses of an OMPL path's states.
std::vector<Pose> posesOf(const ExtractionProblem& problem, const std::vector<ompl::base::State*>& states);

}  // namespace unbolt
