#include "core/Scene.h"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "core/Errors.h"

namespace unbolt {

Aabb Part::bounds() const {
    Aabb box = mesh.bounds();
    for (const auto& p : pieces) box.add(p.bounds());
    return box;
}

Aabb Scene::fixedBounds() const {
    Aabb box;
    for (std::size_t i = 1; i < parts.size(); ++i) box.add(parts[i].bounds());
    return box;
}

double Scene::scale() const {
    Aabb box;
    for (const auto& p : parts) box.add(p.bounds());
    return box.largestExtent();
}

Eigen::Vector3d Scene::rotationCenter() const {
    const Part& part = moving();
    // Area-weighted moments of the triangles (welding-independent, frame-covariant), about the box centre o so
    // the numbers stay of the part's size far from the origin.
    const Aabb box = part.bounds();
    const Eigen::Vector3d o = box.center();
    double area = 0.0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    for (const auto& t : part.mesh.triangles) {
        const Eigen::Vector3d a = part.mesh.vertices[static_cast<std::size_t>(t[0])] - o;
        const Eigen::Vector3d b = part.mesh.vertices[static_cast<std::size_t>(t[1])] - o;
        const Eigen::Vector3d c = part.mesh.vertices[static_cast<std::size_t>(t[2])] - o;
        const double A = 0.5 * (b - a).cross(c - a).norm();
        const Eigen::Vector3d g = (a + b + c) / 3.0;
        area += A;
        first += A * g;
        // integral of x x^T over the triangle: A/12 (sum of v v^T + 9 g g^T)
        second += A / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + 9.0 * g * g.transpose());
    }
    if (!(area > 0)) return o;
    const Eigen::Vector3d mean = first / area;
    const Eigen::Matrix3d cov = second / area - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
    if (solver.info() != Eigen::Success) return o;
    const Eigen::Matrix3d axes = solver.eigenvectors();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    auto extend = [&](const Eigen::Vector3d& p) {
        const Eigen::Vector3d q = axes.transpose() * (p - o - mean);
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    };
    for (const auto& v : part.mesh.vertices) extend(v);
    for (const auto& piece : part.pieces)
        for (const auto& p : piece.points) extend(p);
    // Where the two agree to rounding (an axis-aligned symmetric part), the box centre: bit-stable across units.
    const Eigen::Vector3d offset = mean + axes * (0.5 * (lo + hi));
    return offset.norm() <= 1e-9 * box.largestExtent() ? o : Eigen::Vector3d(o + offset);
}

double Scene::movingRadius() const {
    const Eigen::Vector3d c = rotationCenter();
    double r = 0.0;
    for (const auto& v : moving().mesh.vertices) r = std::max(r, (v - c).norm());
    for (const auto& piece : moving().pieces)
        for (const auto& p : piece.points) r = std::max(r, (p - c).norm());
    return r;
}

double Scene::thinnestPiece() const {
    double thinnest = std::numeric_limits<double>::infinity();
    for (const auto& part : parts)
        for (const auto& piece : part.pieces)
            if (piece.points.size() >= 4) thinnest = std::min(thinnest, piece.thickness());
    return thinnest;
}

std::size_t Scene::pieceCount() const {
    std::size_t n = 0;
    for (const auto& p : parts) n += p.pieces.size();
    return n;
}

std::string Scene::pieceSummary() const {
    std::string out = "convex pieces";
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const Part& p = parts[i];
        const PartReport& r = p.report;
        out += (i == 0 ? " of " : "; of ") + p.name + ": ";
        if (r.exactPieces + r.hacdPieces + r.surfacePieces == 0) {
            out += std::to_string(p.pieces.size()) + " exact by construction";
            continue;
        }
        std::string items;
        auto item = [&](std::size_t n, const char* what) {
            if (n) items += (items.empty() ? "" : ", ") + std::to_string(n) + " " + what;
        };
        item(r.exactPieces, "exact");
        item(r.hacdPieces, "verified HACD");
        item(r.surfacePieces, "surface triangles");
        out += items;
    }
    return out;
}

void Scene::validate() const {
    const std::string where = name.empty() ? std::string("scene") : name;
    if (parts.size() < 2)
        throw InputError(where, "needs a moving part and at least one fixed part, has " + std::to_string(parts.size()),
                         "add 1.obj (fixed) next to 0.obj (moving)");
    for (const auto& part : parts) {
        if (part.pieces.empty())
            throw InputError(part.source.empty() ? part.name : part.source, "part has no convex pieces",
                             "check that the mesh is closed and non-empty");
        for (const auto& piece : part.pieces)
            if (piece.points.size() < 3)
                throw InputError(part.source.empty() ? part.name : part.source,
                                 "a convex piece has fewer than 3 points", "repair the mesh");
    }
    if (!(scale() > 0) || !std::isfinite(scale()))
        throw InputError(where, "assembly has zero or non-finite size", "check the mesh coordinates");
    if (penetrationTolerance && !(*penetrationTolerance > 0))
        throw InputError(where, "penetration tolerance must be > 0, got " + std::to_string(*penetrationTolerance),
                         "set a positive value or leave it unset");
}

}  // namespace unbolt
