#include "core/ToleranceRule.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

#include "core/CollisionChecker.h"
#include "core/Decomposition.h"
#include "core/TriangleChecker.h"

namespace unbolt {

namespace {

/// The scene's exact geometry as convex pieces: each closed convex component of a part's mesh as one piece,
/// every other triangle as a flat surface piece. For a translation from a pose where they do not cross, these
/// touch exactly when the triangle meshes touch, and their free travel needs no decomposition.
std::shared_ptr<Scene> exactPieceScene(const Scene& scene) {
    auto exact = std::make_shared<Scene>(scene);
    for (auto& part : exact->parts) {
        part.pieces.clear();
        const Mesh outward = orientOutward(part.mesh);
        for (const Mesh& component : connectedComponents(outward)) {
            const double extent = component.bounds().largestExtent();
            if (isClosed(component) && isConvex(component, 1e-5 * extent)) {
                part.pieces.push_back(ConvexPiece::fromMesh(component));
                continue;
            }
            const auto surface = surfacePieces(component);
            part.pieces.insert(part.pieces.end(), surface.begin(), surface.end());
        }
    }
    return exact;
}

/// How far the moving part translates from the start along unit `dir` before it touches the fixed parts:
/// conservative advancement on the exact pieces (each step the smallest gap / approach rate of the pairs
/// within the search radius, which never passes through a wall), the radius growing while nothing is near;
/// up to `cap`.
double travel(const CollisionChecker& exact, const TriangleChecker& triangles, const Eigen::Vector3d& dir, double cap,
              double eps) {
    double t = 0.0;
    const double firstNudge = 100.0 * eps, maxNudge = 1e6 * eps;  // 1e-7 L .. 1e-3 L
    double nudge = firstNudge;
    double radius = 1e5 * eps;  // 1e-4 L: nearby pairs only, doubled while none limits the step
    for (int i = 0; i < 4000 && t < cap; ++i) {
        Pose pose;
        pose.translation = t * dir;
        const double reach = std::min(radius, cap - t);
        const double free = exact.freeTravel(pose, dir, reach);
        if (free > eps) {
            t += free;
            nudge = firstNudge;
            radius = free >= reach ? 2.0 * radius : std::max(1e5 * eps, 2.0 * free);
            continue;
        }
        // In contact: touching says nothing about which way is free. Step a little and see whether the
        // surfaces meet (moving into the contact) or part (moving away from it); steps double while the part
        // stays clear (sliding along a face), up to 1e-3 L, each landing pose checked.
        pose.translation = (t + nudge) * dir;
        if (triangles.touches(pose)) {
            if (nudge <= firstNudge) break;
            nudge = firstNudge;
            continue;
        }
        t += nudge;
        nudge = std::min(2.0 * nudge, maxNudge);
    }
    return std::min(t, cap);
}

/// Roughly uniform unit directions on a hemisphere (Fibonacci lattice): one of each +/- pair.
std::vector<Eigen::Vector3d> hemisphere(int n) {
    std::vector<Eigen::Vector3d> out;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - (i + 0.5) / n;  // (0, 1]
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = golden * i;
        out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
    return out;
}

}  // namespace

DerivedTolerance deriveTolerance(const Scene& scene) {
    DerivedTolerance out;
    const double L = scene.scale();
    const double eps = 1e-9 * L;
    auto shared = std::make_shared<Scene>(scene);
    const TriangleChecker triangles(shared, eps);
    const CollisionChecker exact(exactPieceScene(scene), eps);

    std::vector<Eigen::Vector3d> dirs;
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
            for (int z = -1; z <= 1; ++z) {
                const Eigen::Vector3d d(x, y, z);
                // One of each +/- pair: the first non-zero coordinate positive.
                if (d.isZero() || (x < 0) || (x == 0 && y < 0) || (x == 0 && y == 0 && z < 0)) continue;
                dirs.push_back(d.normalized());
            }
    const Mesh& moving = scene.moving().mesh;
    if (moving.vertices.size() >= 3) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (const auto& v : moving.vertices) mean += v;
        mean /= static_cast<double>(moving.vertices.size());
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (const auto& v : moving.vertices) cov += (v - mean) * (v - mean).transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
        for (int i = 0; i < 3; ++i) dirs.push_back(eig.eigenvectors().col(i).normalized());
    }
    for (const auto& d : hemisphere(kFibonacciDirections)) dirs.push_back(d);

    const double cap = 0.5 * L;
    double smallest = std::numeric_limits<double>::infinity();
    Eigen::Vector3d along = Eigen::Vector3d::UnitX();
    bool wedged = false;
    for (const auto& d : dirs) {
        // Only the smallest span matters: a direction whose first travel already exceeds it is dropped.
        const double there = travel(exact, triangles, d, std::min(cap, smallest), eps);
        if (there >= smallest) continue;
        const double span = there + travel(exact, triangles, -d, std::min(cap, smallest - there), eps);
        if (span <= 2 * eps) {
            wedged = true;
            continue;
        }
        if (span < smallest) {
            smallest = span;
            along = d;
        }
    }
    std::ostringstream rule;
    rule.precision(4);
    if (!std::isfinite(smallest)) {
        out.tolerance = 1e-3 * L;
        rule << "1e-3 L: the part cannot move along any probed direction (touching on both sides or "
                "penetrating at the start)";
    } else {
        out.clearance = 0.5 * smallest;
        out.tolerance = std::clamp(kToleranceMargin * kToleranceOfClearance * out.clearance, 1e-7 * L, 1e-3 * L);
        rule << kToleranceMargin * kToleranceOfClearance << " x clearance " << out.clearance << " (half the smallest free play, "
             << smallest << " along (" << along.x() << ", " << along.y() << ", " << along.z()
             << "), of " << 2 * dirs.size() << " probed directions), clamped to [1e-7 L, 1e-3 L]";
        if (wedged) rule << "; some directions are blocked both ways (contact at the start)";
    }
    out.rule = rule.str();
    return out;
}

}  // namespace unbolt
