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
    /// A complete piece's edge directions (unit, n or -n once): the edges between two faces of different planes,
    /// at most kMaxPieceEdges (else none). With the face normals, what the separating axis theorem needs.
    std::vector<btVector3> edges;
};

/// At most this many edge directions are kept per piece; a piece with more keeps none (EPA judges its depth).
constexpr std::size_t kMaxPieceEdges = 16;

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

/// What the separating axis theorem says of a pair GJK found overlapping, against a depth.
enum class AxisDepth {
    Shallow,  ///< an axis shows the overlap no deeper than it (a translation that short along it separates them)
    Deep,     ///< the whole set shows it deeper, by more than the pieces' slack: the pair is deeper
    Unknown   ///< neither proven (not the whole set, or within the slack): EPA decides
};

/// The pair's depth against `depth`, by forEachSatAxis.
AxisDepth axisDepth(const btConvexHullShape& moving, const btTransform& tf, const PieceAxes& movingAxes,
                    const btConvexHullShape& fixed, const PieceAxes& fixedAxes, double depth);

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

/// The separating axis theorem is run on a pair only up to this many (axis, point) extents, about one EPA run.
constexpr double kMaxAxisWork = 2048;

/// Calls visit(n, gap) for each candidate axis of the separating axis theorem on a (moving, fixed) pair: the
/// face axes of both and the cross products of their edges. n is a unit world direction pointing from the
/// fixed piece to the moving one, gap their separation along it (the gap between their extents, negative when
/// these overlap by that much). Along any unit n the signed distance never falls below that gap (a translation
/// of -gap along n separates them), so every axis bounds the pair's depth; for two convex polyhedra the least
/// overlap over the whole set is their penetration depth, along its axis. visit returns false to stop. Visits
/// nothing unless both pieces are complete with their edges and the set costs at most kMaxAxisWork. Returns
/// true when the whole set was visited (no two edges too near parallel for their axis to be known, not stopped).
template <typename Visit>
bool forEachSatAxis(const btConvexHullShape& moving, const btTransform& tf, const PieceAxes& movingAxes,
                    const btConvexHullShape& fixed, const PieceAxes& fixedAxes, Visit&& visit) {
    const double np = moving.getNumPoints(), fp = fixed.getNumPoints();
    const double work = static_cast<double>(fixedAxes.axes.size()) * np +
                        static_cast<double>(movingAxes.axes.size()) * fp +
                        static_cast<double>(movingAxes.edges.size() * fixedAxes.edges.size()) * (np + fp);
    if (!movingAxes.complete || !fixedAxes.complete || movingAxes.edges.empty() || fixedAxes.edges.empty() ||
        work > kMaxAxisWork)
        return false;
    const btMatrix3x3& basis = tf.getBasis();
    const auto side = [&](const btVector3& n, double mlo, double mhi, double flo, double fhi) {
        const double above = mlo - fhi, below = flo - mhi;  // the moving piece on n's side of the fixed, or not
        return above >= below ? visit(n, above) : visit(-n, below);
    };
    const auto worldAxis = [&](const btVector3& n) {  // both extents along a world direction
        double mlo, mhi, flo, fhi;
        hullExtent(moving, n * basis, mlo, mhi);  // the world axis in the moving piece's frame
        const double off = n.dot(tf.getOrigin());
        hullExtent(fixed, n, flo, fhi);
        return side(n, mlo + off, mhi + off, flo, fhi);
    };
    for (const PieceAxis& a : fixedAxes.axes) {
        double lo, hi;
        hullExtent(moving, a.n * basis, lo, hi);
        const double off = a.n.dot(tf.getOrigin());
        if (!side(a.n, lo + off, hi + off, a.lo, a.hi)) return false;
    }
    for (const PieceAxis& a : movingAxes.axes) {
        const btVector3 n = basis * a.n;
        const double off = n.dot(tf.getOrigin());
        double lo, hi;
        hullExtent(fixed, n, lo, hi);
        if (!side(n, a.lo + off, a.hi + off, lo, hi)) return false;
    }
    bool whole = true;
    for (const btVector3& em : movingAxes.edges) {
        const btVector3 ew = basis * em;
        for (const btVector3& ef : fixedAxes.edges) {
            btVector3 n = ew.cross(ef);
            const double sine = n.length();
            if (sine < 1e-6) {  // parallel: no axis of their own; nearly so: one not known to the slack
                whole = whole && sine == 0.0;
                continue;
            }
            if (!worldAxis(n / sine)) return false;
        }
    }
    return whole;
}

}  // namespace unbolt::detail
