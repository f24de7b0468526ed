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
        const double bound = (b.translation - a.translation).norm() + a.rotation.angularDistance(b.rotation) * radius;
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

/// Walks the path in sub-steps of `step` (moving-point displacement), recording depth(pose) at each.
template <typename Depth>
PathCheckResult walkPath(const ExtractionProblem& problem, const std::vector<Pose>& path, double step, Depth&& depth) {
    PathCheckResult result;
    if (path.empty()) {
        result.valid = false;
        return result;
    }
    if (!(step > 0)) step = std::min(problem.tolerance, problem.motionStep);
    const double radius = problem.scene->movingRadius();
    auto check = [&](const Pose& pose, long segment) {
        const double d = depth(pose);
        ++result.posesChecked;
        result.maxDepth = std::max(result.maxDepth, d);
        if (d > problem.tolerance && result.valid) {
            result.valid = false;
            result.firstInvalidSegment = segment;
        }
    };
    forEachPoseAlong(path, step, radius,
                     [&](const Pose& p, std::size_t segment, double) { check(p, static_cast<long>(segment)); });
    const auto* goal = dynamic_cast<const DisassembledGoal*>(problem.pdef->getGoal().get());
    result.endsInGoal = goal && goal->isDisassembled(path.back());
    return result;
}

}  // namespace

PathCheckResult checkPath(const ExtractionProblem& problem, const std::vector<Pose>& path, double step) {
    return walkPath(problem, path, step, [&](const Pose& p) { return problem.checker->penetrationDepth(p); });
}

PathCheckResult checkPathOnTriangles(const ExtractionProblem& problem, const std::vector<Pose>& path, double step) {
    // The same verdict as a walk in steps of `step`, with fewer poses: where the triangles are a distance d
    // apart, no pose within d + tolerance of displacement can cross deeper than the tolerance (depth grows
    // no faster than displacement), so the walk skips that far and measures the depth only where they meet.
    PathCheckResult result;
    if (path.empty()) {
        result.valid = false;
        return result;
    }
    if (!(step > 0)) step = std::min(problem.tolerance, problem.motionStep);
    const TriangleChecker triangles(problem.scene, problem.tolerance);
    const double radius = problem.scene->movingRadius();
    auto measure = [&](const Pose& pose, long segment) {
        ++result.posesChecked;
        const double apart = triangles.distance(pose);
        double depth = 0.0;
        if (!(apart > 0)) depth = triangles.penetrationDepth(pose);
        result.maxDepth = std::max(result.maxDepth, depth);
        if (depth > problem.tolerance && result.valid) {
            result.valid = false;
            result.firstInvalidSegment = segment;
        }
        return apart;
    };
    double apart = measure(path.front(), 0);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const Pose& a = path[i];
        const Pose& b = path[i + 1];
        const double bound = (b.translation - a.translation).norm() + a.rotation.angularDistance(b.rotation) * radius;
        double t = 0.0;
        while (t < 1.0) {
            const double advance = apart > 0 ? apart + problem.tolerance : step;
            t = bound > 0 ? std::min(1.0, t + advance / bound) : 1.0;
            Pose p;
            p.translation = (1 - t) * a.translation + t * b.translation;
            p.rotation = a.rotation.slerp(t, b.rotation);
            apart = measure(p, static_cast<long>(i));
        }
    }
    const auto* goal = dynamic_cast<const DisassembledGoal*>(problem.pdef->getGoal().get());
    result.endsInGoal = goal && goal->isDisassembled(path.back());
    return result;
}

}  // namespace unbolt
