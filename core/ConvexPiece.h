#pragma once
// A convex piece of a part: the unit of collision checking.
#include <vector>

#include "core/Mesh.h"

namespace unbolt {

/// A convex polytope given by its vertices, with the hull's triangles for rendering and export.
struct ConvexPiece {
    std::vector<Eigen::Vector3d> points;
    std::vector<std::array<int, 3>> triangles;  ///< optional; empty when only points are known

    /// Builds a piece from a closed convex mesh (its vertices and triangles).
    static ConvexPiece fromMesh(const Mesh& mesh);
    /// Builds a piece from points alone; the hull triangles are computed.
    static ConvexPiece fromPoints(std::vector<Eigen::Vector3d> points);
    /// A flat surface piece: one triangle (exact for any continuous motion from a valid start).
    static ConvexPiece fromTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
    bool flat() const { return points.size() < 4; }
    /// True when p lies inside the hull or within `slack` outside every face plane (solid pieces only).
    bool contains(const Eigen::Vector3d& p, double slack) const;

    Aabb bounds() const;
    /// Smallest width over the hull's face normals: how thin a wall this piece is.
    double thickness() const;
    /// The piece as a mesh (hull triangles).
    Mesh toMesh() const;
};

}  // namespace unbolt
