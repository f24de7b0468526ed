#pragma once
// Private to core/: each convex piece's separating-axis candidates (its face normals and extents), the cheap
// tests CollisionChecker runs on them before GJK and EPA.
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/ConvexPiece.h"

namespace unbolt::detail {

/// A separating-axis candidate of one piece, in the piece's own frame: a unit direction and the piece's extent
/// [lo, hi] along it. A piece's axes are its face normals (a flat piece: its normal and in-plane edge normals),
/// n and -n once.
struct PieceAxis {
    btVector3 n;
    double lo, hi;
};

/// At most this many axes are kept per piece (any subset is sound: a pair separated along one is separated).
constexpr std::size_t kMaxPieceAxes = 32;
/// Moving pieces with at most this many axes also test them against a fixed leaf's box before the exact tests.
constexpr std::size_t kNodePieceAxes = 8;

/// A piece's axes, and whether their slabs intersect to the piece itself (within `slack`): every face normal is
/// among them, checked on a closed triangulation whose every triangle is a face of the hull (its plane supports
/// all points). Only such a piece proves a point inside it deep (vertexDeeper).
struct PieceAxes {
    std::vector<PieceAxis> axes;
    bool complete = false;
    double slack = 0.0;  ///< the slabs' excess over the hull: merged normals (within 1.5e-6 rad) x the piece's size
};

/// The piece's axes (in its own frame) and whether they are complete.
PieceAxes pieceAxes(const ConvexPiece& piece);

/// For a flat (triangle) fixed piece: true when the moving piece lies beyond one of the triangle's edges,
/// in the triangle's plane, by more than `grow` (the separating axes GJK would find for a piece beside the
/// triangle, at three support queries instead of a GJK run; with grow = -tolerance, a translation shorter
/// than the tolerance separates them).
bool outsideAnEdge(const btConvexShape& piece, const btTransform& tf, const btConvexHullShape& triangle, double grow);

/// True when a point of `shape` (placed by `tf` into the frame of `axes`) lies inside the piece of `axes`
/// farther than `depth` from each of its face planes: no translation up to `depth` moves that point out,
/// so the pair is deeper than `depth`. Only for a piece whose axes hold all its face normals (then their
/// slabs intersect to the piece; a flat piece's own plane gives no depth).
bool vertexDeeper(const btConvexHullShape& shape, const btTransform& tf, const PieceAxes& axes, double depth);

/// Extent [lo, hi] of a hull's points along `dir` (in the hull's frame).
inline void hullExtent(const btConvexHullShape& shape, const btVector3& dir, double& lo, double& hi) {
    lo = 1e300;
    hi = -1e300;
    for (int k = 0; k < shape.getNumPoints(); ++k) {
        const double d = dir.dot(shape.getUnscaledPoints()[k]);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
}

}  // namespace unbolt::detail
