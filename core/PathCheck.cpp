#include "core/PathCheck.h"

#include <cmath>

#include "core/DisassembledGoal.h"
#include "core/TriangleChecker.h"

namespace unbolt {

std::vector<Pose> posesOf(const ExtractionProblem& problem, const std::vector<ompl::base::State*>& states) {
    std::vector<Pose> poses;
    poses.reserve(states.size());
    for (const auto* s : states) poses.push_back(problem.poseOf(s));
    return poses;
}

void forEachPoseAlong(const std::vector<Pose>& path, double step, double radius,
                      const std::function<void(const Pose&, std::size_t, double)>& visit) {
    if (path.empty()) return;
    visit(path.front(), 0, 0.0);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const Pose& a = path[i];
        const Pose& b = path[i + 1];
        const double bound = pointTravel(a, b, radius);
        const int n = std::max(1, static_cast<int>(std::ceil(bound / step)));
        for (int k = 1; k <= n; ++k) {
            const double t = static_cast<double>(k) / n;
            Pose p;
            p.translation = (1 - t) * a.translation + t * b.translation;
            p.rotation = a.rotation.slerp(t, b.rotation);
            visit(p, i, t);
        }
    }
}

namespace {

/// Walks the path, measuring depth(pose) where the parts meet. `apart(pose)` is a lower bound on the
/// distance between the parts (0 when they touch or cross): where it is d > 0 no pose within d + tolerance of
/// displacement can be deeper than the tolerance (depth grows no faster than displacement), so the walk skips
/// that far; where they meet it steps by `step` (so a corner clipped between two checks shows).
template <typename Apart, typename Depth>
PathCheckResult walkPath(const ExtractionProblem& problem, const std::vector<Pose>& path, double step, Apart&& apart,
                         Depth&& depth) {
    PathCheckResult result;
    if (path.empty()) {
        result.valid = false;
        return result;
    }
    if (!(step > 0)) step = std::min(problem.tolerance, problem.motionStep);
    const double radius = problem.scene->movingRadius();
    auto measure = [&](const Pose& pose, long segment) {
        ++result.posesChecked;
        const double gap = apart(pose);
        const double d = gap > 0 ? 0.0 : depth(pose);
        result.maxDepth = std::max(result.maxDepth, d);
        if (d > problem.tolerance && result.valid) {
            result.valid = false;
            result.firstInvalidSegment = segment;
        }
        return gap;
    };
    double gap = measure(path.front(), 0);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const Pose& a = path[i];
        const Pose& b = path[i + 1];
        const double bound = pointTravel(a, b, radius);
        double t = 0.0;
        while (t < 1.0) {
            const double advance = gap > 0 ? gap + problem.tolerance : step;
            t = bound > 0 ? std::min(1.0, t + advance / bound) : 1.0;
            Pose p;
            p.translation = (1 - t) * a.translation + t * b.translation;
            p.rotation = a.rotation.slerp(t, b.rotation);
            gap = measure(p, static_cast<long>(i));
        }
    }
    const auto* goal = dynamic_cast<const DisassembledGoal*>(problem.pdef->getGoal().get());
    result.endsInGoal = goal && goal->isDisassembled(path.back());
    return result;
}

}  // namespace

PathCheckResult checkPath(const ExtractionProblem& problem, const std::vector<Pose>& path, double step) {
    // Gaps are looked for only this far: a wider one is skipped in steps of it (few candidate pairs each).
    const double searchRadius = std::min(0.05 * problem.scale, 16.0 * problem.tolerance);
    return walkPath(
        problem, path, step, [&](const Pose& p) { return std::max(0.0, problem.checker->signedDistance(p, searchRadius)); },
        [&](const Pose& p) { return problem.checker->penetrationDepth(p); });
}

PathCheckResult checkPathOnTriangles(const ExtractionProblem& problem, const std::vector<Pose>& path, double step) {
    const TriangleChecker triangles(problem.scene, problem.tolerance);
    return walkPath(
        problem, path, step, [&](const Pose& p) { return triangles.distance(p, 0.5); },  // a lower bound, faster
        [&](const Pose& p) { return triangles.penetrationDepth(p); });
}

}  // namespace unbolt
