#include "sequence/StepCheck.h"

#include <algorithm>
#include <cmath>

#include "sequence/Candidate.h"

namespace unbolt::sequence {

namespace {

bool turns(const Pose& p) { return p.rotation.angularDistance(Eigen::Quaterniond::Identity()) > 0; }

/// The box of `box` turned by `pose` about `center` and translated (its corners posed: a box holding it).
Aabb posedBox(const Aabb& box, const Eigen::Vector3d& center, const Pose& pose) {
    Aabb out;
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d corner((k & 1) ? box.max.x() : box.min.x(), (k & 2) ? box.max.y() : box.min.y(),
                                     (k & 4) ? box.max.z() : box.min.z());
        out.add(Eigen::Vector3d(pose.rotation * (corner - center) + center + pose.translation));
    }
    return out;
}

/// Smallest gap between two boxes along some axis (negative: they overlap along every axis).
double boxGap(const Aabb& a, const Aabb& b) {
    return (b.min - a.max).cwiseMax(a.min - b.max).maxCoeff();
}

/// The last parameter s in [0, 1] at which `box` translated by (1 - s) a + s b comes within `pad` of `other`
/// (-1: never). The set of such s is an interval (each axis gives one, linear in s).
double lastMeeting(const Aabb& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Aabb& other, double pad) {
    double lo = 0.0, hi = 1.0;
    const Eigen::Vector3d d = b - a;
    for (int k = 0; k < 3; ++k) {
        // box.min + a + s d <= other.max + pad  and  box.max + a + s d >= other.min - pad
        const double upper = other.max[k] + pad - box.min[k] - a[k], lower = other.min[k] - pad - box.max[k] - a[k];
        if (std::abs(d[k]) < 1e-300) {
            if (upper < 0 || lower > 0) return -1.0;
            continue;
        }
        double s0 = lower / d[k], s1 = upper / d[k];
        if (s0 > s1) std::swap(s0, s1);
        lo = std::max(lo, s0);
        hi = std::min(hi, s1);
        if (lo > hi) return -1.0;
    }
    return hi;
}

/// `path` without its tail where the part, translating, stays clear (by more than `pad`) of the box of every part
/// in `others`: no pair can come within the tolerance there, so walking it would prove nothing more.
std::vector<Pose> withoutClearTail(const MultiPartAssembly& assembly, std::size_t part,
                                   const std::vector<std::size_t>& others, std::vector<Pose> path, double pad) {
    const Aabb& box = assembly.boxes.at(part);
    while (path.size() >= 2) {
        const Pose& a = path[path.size() - 2];
        const Pose& b = path.back();
        if (turns(a) || turns(b)) break;
        double last = -1.0;
        for (std::size_t o : others)
            last = std::max(last, lastMeeting(box, a.translation, b.translation, assembly.boxes.at(o), pad));
        if (last >= 1.0) break;
        if (last < 0) {
            path.pop_back();  // the whole segment is clear
            continue;
        }
        path.back() = interpolate(a, b, last);
        break;
    }
    return path;
}

}  // namespace

Aabb sweptBox(const Aabb& partBox, const Eigen::Vector3d& center, double radius, const std::vector<Pose>& path) {
    // A straight motion between two poses translates the centre along the segment (and slerps the rotation):
    // the boxes at the waypoints bound the whole motion when it does not turn, the balls about the centre when it
    // does (both sets are convex, so the segment's poses lie in the hull of its two ends' boxes).
    const bool turning = std::any_of(path.begin(), path.end(), turns);
    Aabb out;
    for (const Pose& p : path) {
        if (turning) {
            const Eigen::Vector3d c = center + p.translation;
            out.add(Eigen::Vector3d(c - Eigen::Vector3d::Constant(radius)));
            out.add(Eigen::Vector3d(c + Eigen::Vector3d::Constant(radius)));
        } else {
            out.add(Eigen::Vector3d(partBox.min + p.translation));
            out.add(Eigen::Vector3d(partBox.max + p.translation));
        }
    }
    return out;
}

std::vector<std::size_t> partsNear(const MultiPartAssembly& assembly, const std::vector<std::size_t>& others,
                                   const Aabb& box, double pad) {
    std::vector<std::size_t> out;
    for (std::size_t o : others)
        if (boxGap(box, assembly.boxes.at(o)) <= pad) out.push_back(o);
    return out;
}

StepVerdict checkStepPath(const MultiPartAssembly& assembly, std::size_t part, const std::vector<std::size_t>& others,
                          const std::vector<Pose>& path) {
    StepVerdict v;
    const Aabb& box = assembly.boxes.at(part);
    const Eigen::Vector3d& center = assembly.centers.at(part);
    // Boxes within the tolerance (and a rounding pad) may hold touching pieces: those parts are checked.
    const double pad = assembly.tolerance + 1e-9 * assembly.scale;
    const std::vector<std::size_t> near = partsNear(assembly, others, sweptBox(box, center, assembly.radii.at(part), path), pad);
    // The part's last box clear of the box of every present part: the hulls are apart and neither box holds the
    // other, Assemble-Them-All's "disassembled" on all of them (the near parts' goal test is then implied too).
    Aabb rest;
    for (std::size_t o : others) rest.add(assembly.boxes.at(o));
    const bool clear = !path.empty() && boxGap(posedBox(box, center, path.back()), rest) > 1e-9 * assembly.scale;
    const bool local = clear && !near.empty() && near.size() < others.size();
    const std::vector<std::size_t>& over = local ? near : others;
    const ExtractionProblem problem = stepProblem(assembly, part, over);
    // Where the end is clear the walk stops where the part leaves the last box it meets (the goal holds at the end).
    const std::vector<Pose> walked = clear ? withoutClearTail(assembly, part, others, path, pad) : path;
    // Never sampled coarser than the check over every present part: the floor from the thinnest piece of all.
    double thinnest = assembly.thinnest.at(part);
    for (std::size_t o : others) thinnest = std::min(thinnest, assembly.thinnest.at(o));
    const double motionStep = std::isfinite(thinnest) ? std::min(problem.motionStep, 0.5 * thinnest) : problem.motionStep;
    const double step = kPathCheckFloor * std::min(problem.tolerance, motionStep);
    const std::uint64_t before = problem.checker->queryCount();
    v.pieces = checkPath(problem, walked, step);
    v.triangles = checkPathOnTriangles(problem, walked, step);
    if (clear) v.pieces.endsInGoal = v.triangles.endsInGoal = true;  // the box test at the end
    v.checks = problem.checker->queryCount() - before;
    v.rotationCenter = problem.scene->rotationCenter();
    v.partsChecked = over.size();
    v.local = local;
    return v;
}

}  // namespace unbolt::sequence
