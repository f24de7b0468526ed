#pragma once
// Shared by the scenario tests: translation probes from the start, registry look-up, test names.
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "assets/Scenarios.h"
#include "core/CollisionChecker.h"
#include "core/DisassembledGoal.h"
#include "core/Problem.h"

namespace unbolt {

inline Pose at(const Eigen::Vector3d& t) {
    Pose p;
    p.translation = t;
    return p;
}

/// First invalid translation along the path checked every `step`, or none.
inline std::optional<Eigen::Vector3d> firstCollision(const CollisionChecker& checker, const std::vector<Eigen::Vector3d>& path,
                                              double step) {
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const Eigen::Vector3d d = path[i + 1] - path[i];
        const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
        for (int k = 0; k <= n; ++k) {
            const Eigen::Vector3d t = path[i] + d * (static_cast<double>(k) / n);
            if (!checker.isValid(at(t))) return t;
        }
    }
    return std::nullopt;
}

/// Whether the straight translation from the start along `dir` reaches the disassembled goal with every
/// pose on the way (checked every `step`) collision-free, within `maxDistance`.
inline bool straightProbeExtracts(const ExtractionProblem& p, const Eigen::Vector3d& dir, double maxDistance, double step) {
    const auto goal = std::dynamic_pointer_cast<DisassembledGoal>(p.pdef->getGoal());
    if (!goal) throw std::logic_error("goal is not a DisassembledGoal");
    for (double t = step; t <= maxDistance; t += step) {
        const Pose pose = at(dir * t);
        if (!p.checker->isValid(pose)) return false;
        if (goal->isDisassembled(pose)) return true;
    }
    return false;
}

/// Unit vectors on a Fibonacci sphere (n of them), turned by a seeded random rotation.
inline std::vector<Eigen::Vector3d> fibonacciDirections(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss;
    const Eigen::Quaterniond turn = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
    const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
    std::vector<Eigen::Vector3d> dirs;
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - (i + 0.5) * 2.0 / n, r = std::sqrt(1.0 - z * z);
        dirs.push_back(turn * Eigen::Vector3d(r * std::cos(golden * i), r * std::sin(golden * i), z));
    }
    return dirs;
}

/// The probe directions: 500 on a Fibonacci sphere (turned by a seeded random rotation) and, as
/// MateVec-TRRT's mating vectors, both signs of every face normal of every part.
inline std::vector<Eigen::Vector3d> probeDirections(const Scene& scene, unsigned seed) {
    std::vector<Eigen::Vector3d> dirs = fibonacciDirections(500, seed);
    for (const auto& part : scene.parts)
        for (const auto& tri : part.mesh.triangles) {
            const auto& v = part.mesh.vertices;
            const Eigen::Vector3d nrm = (v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]);
            if (nrm.norm() < 1e-12) continue;
            for (const Eigen::Vector3d& d : {Eigen::Vector3d(nrm.normalized()), Eigen::Vector3d(-nrm.normalized())})
                if (std::none_of(dirs.begin(), dirs.end(), [&](const Eigen::Vector3d& e) { return (e - d).norm() < 1e-9; }))
                    dirs.push_back(d);
        }
    return dirs;
}

/// Outcome of walking a one-parameter motion from the start: how far it got collision-free, and whether it
/// reached the disassembled goal on the way.
struct Walk {
    double reached = 0.0;  ///< the last parameter checked valid
    bool extracts = false;
};

/// Walks pose(s) for s = step, 2 step, ... up to `until`, each pose checked on the problem's collision model,
/// until a collision or the goal.
inline Walk walk(const ExtractionProblem& p, const std::function<Pose(double)>& pose, double step, double until) {
    const auto goal = std::dynamic_pointer_cast<DisassembledGoal>(p.pdef->getGoal());
    if (!goal) throw std::logic_error("goal is not a DisassembledGoal");
    Walk w;
    for (double s = step; s <= until + 1e-12; s += step) {
        const Pose q = pose(s);
        if (!p.checker->isValid(q)) return w;
        w.reached = s;
        if (goal->isDisassembled(q)) {
            w.extracts = true;
            return w;
        }
    }
    return w;
}

/// The helix (screw) about `axis` through the rotation centre with `pitch` (length per radian, any sign) at
/// turn angle s; pitch 0 is a pure turn.
inline Pose helixPose(const Eigen::Vector3d& axis, double pitch, double s) {
    Pose q;
    q.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(s, axis));
    q.translation = pitch * s * axis;
    return q;
}

/// The path's translations with every turn left out.
inline std::vector<Pose> withoutTurns(const std::vector<Pose>& path) {
    std::vector<Pose> flat;
    for (const auto& p : path) flat.push_back(at(p.translation));
    return flat;
}

/// The registry entry of a built-in scenario (nullptr if unknown).
inline const assets::ScenarioInfo* scenarioInfo(const std::string& name) {
    for (const auto& i : assets::builtinScenarios())
        if (i.name == name) return &i;
    return nullptr;
}

/// A scenario name as a GoogleTest parameter name ('-' is not allowed).
inline std::string testName(std::string n) {
    for (auto& ch : n)
        if (ch == '-') ch = '_';
    return n;
}

}  // namespace unbolt
