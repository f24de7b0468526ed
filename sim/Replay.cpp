#include "sim/Replay.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/DisassembledGoal.h"
#include "core/Errors.h"

namespace unbolt::sim {

namespace {
constexpr double kClearSearchSteps = 32.0;  // the clearance query looks this many reference advances far
constexpr double kClearRequerySteps = 4.0;  // ... and is asked again once its bound is below this many advances

/// The path as a function of arc length (translation + radius x rotation angle), linear / slerp per segment.
struct Reference {
    std::vector<Pose> poses;
    std::vector<double> s;  // cumulative arc length at each pose
    double radius = 0.0;

    Reference(const std::vector<Pose>& path, double r) : poses(path), radius(r) {
        s.push_back(0.0);
        for (std::size_t i = 1; i < poses.size(); ++i)
            s.push_back(s.back() + (poses[i].translation - poses[i - 1].translation).norm() +
                        radius * poses[i].rotation.angularDistance(poses[i - 1].rotation));
    }
    double length() const { return s.back(); }
    /// Pose at arc length t; `segment` receives the segment index.
    Pose at(double t, long* segment) const {
        if (poses.size() == 1 || t <= 0) {
            *segment = 0;
            return poses.front();
        }
        if (t >= length()) {
            *segment = static_cast<long>(poses.size()) - 2;
            return poses.back();
        }
        const auto it = std::upper_bound(s.begin(), s.end(), t);
        const std::size_t i = static_cast<std::size_t>(it - s.begin()) - 1;
        *segment = static_cast<long>(i);
        const double len = s[i + 1] - s[i];
        const double u = len > 0 ? (t - s[i]) / len : 1.0;
        return interpolate(poses[i], poses[i + 1], u);
    }
};

/// Rotation vector (axis x angle) taking a to b, shortest way.
Eigen::Vector3d rotationVector(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    Eigen::Quaterniond d = b * a.conjugate();
    if (d.w() < 0) d.coeffs() = -d.coeffs();
    const Eigen::AngleAxisd aa(d.normalized());
    return aa.axis() * aa.angle();
}

}  // namespace

ReplayResult replayPath(const ExtractionProblem& problem, const std::vector<Pose>& path, const ReplayOptions& options,
                        const SimOptions& simOptions) {
    const auto t0 = std::chrono::steady_clock::now();
    ReplayResult out;
    out.geometry = problem.scene->pieceSummary();
    out.followTolerance = options.followFactor * problem.tolerance;
    if (path.empty()) {
        out.status = "empty-path";
        return out;
    }
    for (std::size_t i = 0; i < path.size(); ++i)
        if (!path[i].translation.allFinite() || !path[i].rotation.coeffs().allFinite())
            throw InputError("path state " + std::to_string(i), "has a non-finite entry", "replay a finite path");

    SimWorld world(problem, simOptions);
    std::vector<Pose> poses = path;
    for (auto& p : poses) p.rotation.normalize();
    const Reference ref(poses, world.movingRadius());
    const double dt = simOptions.dt;
    double advance = options.stepFraction * problem.scale;
    if (options.maxStepTolerances > 0.0 && problem.tolerance > 0.0)
        advance = std::min(advance, options.maxStepTolerances * problem.tolerance);
    const std::size_t settle = static_cast<std::size_t>(std::max(0, options.settleSteps));
    if (ref.length() / advance + settle > static_cast<double>(options.maxSteps))
        advance = ref.length() / static_cast<double>(std::max<std::size_t>(1, options.maxSteps - settle));
    const std::size_t moveSteps = static_cast<std::size_t>(std::ceil(ref.length() / advance));
    const std::size_t total = moveSteps + settle;
    const double maxForce = options.maxForceFactor * world.pushForce();
    const double radius = world.movingRadius();
    const double clearSearch = kClearSearchSteps * advance, requery = kClearRequerySteps * advance;
    // A lower bound of the clearance at the current pose: the last query's, less every point's travel since
    // (the distance between the parts changes by at most the farthest point's displacement).
    double clearBound = -std::numeric_limits<double>::infinity();
    const auto* goal = dynamic_cast<const DisassembledGoal*>(problem.pdef->getGoal().get());

    world.reset(poses.front());
    long segment = 0;
    Pose target = poses.front();
    for (std::size_t k = 0; k < total; ++k) {
        if (options.progress && k % 256 == 0) options.progress(k, total);
        const double t1 = std::min(ref.length(), static_cast<double>(k + 1) * advance);
        const Pose next = ref.at(t1, &segment);
        const Pose x = world.pose();
        // Servo: velocity after the step = feed-forward + gain x current error / dt (the error then decays by
        // (1 - gain) per step); force = m dv / dt, limited to maxForceFactor pushes.
        const Eigen::Vector3d vff = (next.translation - target.translation) / dt;
        const Eigen::Vector3d vWant = vff + options.trackingGain * (target.translation - x.translation) / dt;
        Eigen::Vector3d force = world.mass() * (vWant - world.linearVelocity()) / dt;
        if (force.norm() > maxForce) force *= maxForce / force.norm();
        Eigen::Vector3d torque = Eigen::Vector3d::Zero();
        if (problem.rotation) {
            const Eigen::Vector3d wff = rotationVector(target.rotation, next.rotation) / dt;
            const Eigen::Vector3d wWant = wff + options.trackingGain * rotationVector(x.rotation, target.rotation) / dt;
            torque = world.inertiaWorld() * (wWant - world.angularVelocity()) / dt;
            const double maxTorque = options.maxForceFactor * world.pushTorque();
            if (torque.norm() > maxTorque) torque *= maxTorque / torque.norm();
        }
        const SimStatus st = world.step(force, torque);
        ++out.steps;
        if (st != SimStatus::Ok) {
            out.status = toString(st);
            break;
        }
        target = next;
        const Pose now = world.pose();
        clearBound -= pointTravel(x, now, radius);
        const double e = pointTravel(now, target, radius);  // tracking error: the farthest point's offset
        out.maxTrackingError = std::max(out.maxTrackingError, e);
        out.maxOrientationError = std::max(out.maxOrientationError, now.rotation.angularDistance(target.rotation));
        if (e > out.followTolerance && out.firstDeviationSegment < 0) out.firstDeviationSegment = segment;
        if (options.depthEvery > 0 && (k % static_cast<std::size_t>(options.depthEvery) == 0 || k + 1 == total)) {
            // One query gives the depth (0 unless some pair overlaps) and the clearance that lets the next steps
            // skip Bullet's narrowphase (SimOptions::clearSkipFactor); while its bound stays above `requery`
            // the depth is proven 0 without asking again.
            if (!(clearBound > requery)) {
                clearBound = problem.checker->signedDistance(now, clearSearch);
                if (clearBound < 0)
                    out.maxPenetration = std::max(out.maxPenetration, problem.checker->penetrationDepth(now));
            }
            world.setClearance(clearBound);
        }
        out.maxBulletDepth = std::max(out.maxBulletDepth, world.lastContactDepth());
        out.maxContactImpulse = std::max(out.maxContactImpulse, world.lastContactImpulse());
        out.totalContactImpulse += world.lastContactImpulse();
        if (world.contactCount() > 0) ++out.contactSteps;
        if (options.keepTrajectory && options.recordEvery > 0 &&
            (k % static_cast<std::size_t>(options.recordEvery) == 0 || k + 1 == total))
            out.trajectory.push_back(now);
    }
    out.clearSteps = world.skippedSteps();
    out.finalPose = world.pose();
    out.finalTrackingError = pointTravel(out.finalPose, poses.back(), radius);
    out.finalOrientationError = out.finalPose.rotation.angularDistance(poses.back().rotation);
    for (std::size_t i = 1; i < poses.size(); ++i) out.referenceTurn += poses[i].rotation.angularDistance(poses[i - 1].rotation);
    out.simulatedTime = static_cast<double>(out.steps) * dt;
    const bool ok = out.status == "ok";
    out.followed = ok && out.maxTrackingError <= out.followTolerance;
    // Reached the goal: the disassembled test on the final pose, or, for a goal pose, the final pose within the
    // follow tolerance of it (the goal's own tolerance is OMPL's threshold, far below any simulated tracking).
    const auto& goalPose = problem.scene->goal;
    out.separated = ok && (goal ? goal->isDisassembled(out.finalPose)
                                : goalPose && pointTravel(out.finalPose, goalPose->pose, radius) <= out.followTolerance);
    out.physical = out.followed && out.separated && out.maxPenetration <= problem.tolerance;
    out.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace unbolt::sim
