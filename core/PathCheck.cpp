#include "core/PathCheck.h"

#include <cmath>

#include "core/CollisionChecker.h"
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
            visit(interpolate(a, b, t), i, t);
        }
    }
}

namespace {
/// Whether the last pose satisfies the problem's goal ("disassembled", or a goal pose within its tolerance).
bool endsInGoal(const ExtractionProblem& problem, const Pose& last) {
    if (const auto* goal = dynamic_cast<const DisassembledGoal*>(problem.pdef->getGoal().get()))
        return goal->isDisassembled(last);
    ompl::base::ScopedState<> state(problem.si);
    problem.setState(state.get(), last);
    return problem.pdef->getGoal()->isSatisfied(state.get());
}
}  // namespace

namespace {

/// What one probe of a pose along a motion gives: the depth there (pieces: measured only where `travel` proves
/// nothing, see walkPath) and how far in the motion's parameter every pose provably stays within the tolerance.
struct Probe {
    double depth = 0.0;
    double travel = 0.0;
};

/// Walks the path with `probe(pose, velocity, angularVelocity, searchRadius, segmentLength)`: from each probed
/// pose it advances as far as the probe proves every pose within the tolerance, and never less than `floor`
/// of moving-point displacement (where the bound proves nothing, e.g. a contact already at the tolerance, the
/// poses are sampled that densely and each is measured). The search radius starts at a few tolerances and
/// doubles while the proof reaches it (as the planner's motion validator does), up to `maxRadius`.
template <typename ProbeFn>
PathCheckResult walkPath(const ExtractionProblem& problem, const std::vector<Pose>& path, double floor,
                         double maxRadius, ProbeFn&& probe) {
    PathCheckResult result;
    if (path.empty()) {
        result.valid = false;
        return result;
    }
    const double tol = problem.tolerance;
    if (!(floor > 0)) floor = kPathCheckFloor * std::min(tol, problem.motionStep);
    // Once a pose is deeper than the tolerance the verdict stands: the rest of that segment is sampled in steps
    // that start at the old walk's step and double, for maxDepth only (deep stretches prove nothing, and floor
    // steps across them cost 10x the old walk), and the walk ends with that segment.
    double coarse = std::max(floor, std::min(tol, problem.motionStep));
    const double pointRadius = problem.scene->movingRadius();
    const double minRadius = std::min(maxRadius, 4.0 * tol);
    double radius = minRadius;
    auto record = [&](const Probe& pr, long segment) {
        ++result.posesChecked;
        result.maxDepth = std::max(result.maxDepth, pr.depth);
        if (pr.depth > tol && result.valid) {
            result.valid = false;
            result.firstInvalidSegment = segment;
        }
    };
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const Pose& a = path[i];
        const Pose& b = path[i + 1];
        const double length = pointTravel(a, b, pointRadius);
        if (!(length > 0)) continue;
        // Per unit of the segment's parameter: the translation and the slerp's constant world angular velocity.
        const Eigen::Vector3d velocity = b.translation - a.translation;
        const Eigen::Vector3d angular = angularVelocity(a, b);
        double t = 0.0;
        Pose pose = a;
        for (;;) {
            const Probe pr = probe(pose, velocity, angular, radius, length);
            // The segment's first pose is the previous segment's last: it counts for that one.
            record(pr, static_cast<long>(t > 0 || i == 0 ? i : i - 1));
            const double reach = pr.travel * length;  // moving-point displacement proved within the tolerance
            double advance = std::max(reach, floor);
            if (!result.valid) {
                advance = std::max(reach, coarse);
                coarse *= 2;
            }
            if (t + advance / length >= 1.0) break;
            radius = reach >= radius ? std::min(maxRadius, 2.0 * radius)
                                     : std::min(maxRadius, std::max(minRadius, 2.0 * reach));
            t += advance / length;
            pose = interpolate(a, b, t);
        }
        if (!result.valid) break;
    }
    // The last pose (of every segment, once: the next segment starts there).
    if (result.valid)
            record(probe(path.back(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), minRadius, 1.0),
               static_cast<long>(path.size() > 1 ? path.size() - 2 : 0));
    result.endsInGoal = endsInGoal(problem, path.back());
    return result;
}

/// How far the walks search for pairs at most (a wider gap is skipped in steps of it).
double maxSearchRadius(const ExtractionProblem& problem) {
    return std::min(0.05 * problem.scale, 256.0 * problem.tolerance);
}

}  // namespace

PathCheckResult checkPath(const ExtractionProblem& problem, const std::vector<Pose>& path, double step) {
    const CollisionChecker& checker = *problem.checker;
    const double tol = problem.tolerance;
    if (!(step > 0)) step = kPathCheckFloor * std::min(tol, problem.motionStep);
    return walkPath(problem, path, step, maxSearchRadius(problem),
                    [&](const Pose& p, const Eigen::Vector3d& v, const Eigen::Vector3d& w, double radius, double length) {
                        Probe pr;
                        const double travel = checker.contactTravel(p, v, w, radius, tol);
                        if (travel < 0) {
                            pr.depth = -travel;  // deeper than the tolerance
                        } else {
                            pr.travel = travel;
                            // Where the bound proves less than the floor the pose itself is measured.
                            if (travel * length < step) pr.depth = checker.penetrationDepth(p);
                        }
                        return pr;
                    });
}

PathCheckResult checkPathOnTriangles(const ExtractionProblem& problem, const std::vector<Pose>& path, double step) {
    const TriangleChecker triangles(problem.scene, problem.tolerance);
    return walkPath(problem, path, step, maxSearchRadius(problem),
                    [&](const Pose& p, const Eigen::Vector3d& v, const Eigen::Vector3d& w, double radius, double) {
                        const TriangleChecker::Travel tr = triangles.contactTravel(p, v, w, radius, problem.tolerance);
                        return Probe{tr.depth, tr.travel};
                    });
}

}  // namespace unbolt
