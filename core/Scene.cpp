#include "core/Scene.h"

#include <cmath>
#include <limits>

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
