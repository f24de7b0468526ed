#include "core/ConvexPiece.h"

#include <LinearMath/btConvexHullComputer.h>

#include <cmath>
#include <limits>

namespace unbolt {

ConvexPiece ConvexPiece::fromMesh(const Mesh& mesh) {
    ConvexPiece piece;
    piece.points = mesh.vertices;
    piece.triangles = mesh.triangles;
    if (mesh.signedVolume() < 0)
        for (auto& t : piece.triangles) std::swap(t[1], t[2]);
    return piece;
}

ConvexPiece ConvexPiece::fromPoints(std::vector<Eigen::Vector3d> points) {
    ConvexPiece piece;
    if (points.size() < 4) {
        piece.points = std::move(points);
        return piece;
    }
    btConvexHullComputer hull;
    hull.compute(points.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)), static_cast<int>(points.size()),
                 0.0, 0.0);
    for (int i = 0; i < hull.vertices.size(); ++i)
        piece.points.emplace_back(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
    for (int f = 0; f < hull.faces.size(); ++f) {
        const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
        std::vector<int> loop;
        const btConvexHullComputer::Edge* e = first;
        do {
            loop.push_back(e->getSourceVertex());
            e = e->getNextEdgeOfFace();
        } while (e != first);
        for (std::size_t k = 1; k + 1 < loop.size(); ++k) piece.triangles.push_back({loop[0], loop[k], loop[k + 1]});
    }
    Mesh m = piece.toMesh();
    if (m.signedVolume() < 0)
        for (auto& t : piece.triangles) std::swap(t[1], t[2]);
    return piece;
}

ConvexPiece ConvexPiece::fromTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    ConvexPiece piece;
    piece.points = {a, b, c};
    piece.triangles = {{0, 1, 2}};
    return piece;
}

bool ConvexPiece::contains(const Eigen::Vector3d& p, double slack) const {
    if (flat() || triangles.empty()) return false;
    for (const auto& t : triangles) {
        const Eigen::Vector3d& a = points[t[0]];
        Eigen::Vector3d n = (points[t[1]] - a).cross(points[t[2]] - a);
        const double len = n.norm();
        if (len < 1e-300) continue;
        if (n.dot(p - a) / len > slack) return false;  // outward normals (positive volume)
    }
    return true;
}

Aabb ConvexPiece::bounds() const {
    Aabb box;
    for (const auto& p : points) box.add(p);
    return box;
}

double ConvexPiece::thickness() const {
    if (triangles.empty()) return bounds().size().minCoeff();
    double thinnest = std::numeric_limits<double>::infinity();
    for (const auto& t : triangles) {
        Eigen::Vector3d n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
        const double len = n.norm();
        if (len < 1e-300) continue;
        n /= len;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto& p : points) {
            const double d = n.dot(p);
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
        thinnest = std::min(thinnest, hi - lo);
    }
    return std::isfinite(thinnest) ? thinnest : bounds().size().minCoeff();
}

Mesh ConvexPiece::toMesh() const {
    Mesh m;
    m.vertices = points;
    m.triangles = triangles;
    return m;
}

}  // namespace unbolt
