#include "core/detail/PieceAxes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "core/BulletShapes.h"

namespace unbolt::detail {

namespace {
/// Points x triangles above this: a piece's completeness is not checked (it is then not used to prove depth).
constexpr double kCompleteCheckWork = 4e6;
}  // namespace

PieceAxes pieceAxes(const ConvexPiece& piece) {
    std::vector<btVector3> dirs;
    bool dropped = false;
    auto add = [&](const Eigen::Vector3d& v) {
        const double len = v.norm();
        if (!(len > 0) || !std::isfinite(len)) return;
        const btVector3 n = toBt(v / len);
        for (const btVector3& d : dirs)
            if (std::abs(d.dot(n)) > 1 - 1e-12) return;
        if (dirs.size() < kMaxPieceAxes)
            dirs.push_back(n);
        else
            dropped = true;
    };
    const auto& p = piece.points;
    if (p.size() == 3) {
        const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
        add(normal);
        for (int e = 0; e < 3; ++e) add((p[(e + 1) % 3] - p[e]).cross(normal));
    } else {
        for (const auto& t : piece.triangles) add((p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]));
    }
    PieceAxes out;
    for (const btVector3& n : dirs) {
        PieceAxis a{n, 1e300, -1e300};
        for (const auto& q : p) {
            const double d = n.dot(toBt(q));
            a.lo = std::min(a.lo, d);
            a.hi = std::max(a.hi, d);
        }
        out.axes.push_back(a);
    }
    const auto& tris = piece.triangles;
    if (p.size() < 4 || tris.empty() || dropped ||
        static_cast<double>(p.size()) * static_cast<double>(tris.size()) > kCompleteCheckWork)
        return out;
    const Aabb box = piece.bounds();
    const double size = (box.max - box.min).norm();
    // Every triangle's edges, sorted: (from, to, triangle).
    std::vector<std::array<int, 3>> directed;
    for (std::size_t t = 0; t < tris.size(); ++t)
        for (int e = 0; e < 3; ++e) directed.push_back({tris[t][e], tris[t][(e + 1) % 3], static_cast<int>(t)});
    std::sort(directed.begin(), directed.end());
    // Closed: every edge is shared by two triangles (as many times each way).
    std::vector<std::pair<int, int>> edges, reversed;
    for (const auto& [a, b, t] : directed) {
        edges.emplace_back(a, b);  // sorted, as `directed` is
        reversed.emplace_back(b, a);
    }
    std::sort(reversed.begin(), reversed.end());
    if (edges != reversed) return out;
    // Each triangle is a hull face: its plane has every point on its inner side.
    for (const auto& t : tris) {
        const Eigen::Vector3d n = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
        const double len = n.norm();
        if (!(len > 0)) continue;  // degenerate: no face of its own (the closed surface still bounds the piece)
        const double offset = n.dot(p[t[0]]) / len;
        for (const auto& q : p)
            if (n.dot(q) / len - offset > 1e-9 * size) return out;
    }
    out.complete = true;
    out.slack = 2e-6 * size;
    // The hull's edges: those whose two triangles lie in different planes (a face's diagonals are not edges).
    const auto normalOf = [&](int t) {
        const auto& tri = tris[static_cast<std::size_t>(t)];
        return (p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]).normalized();
    };
    std::vector<btVector3> hullEdges;
    for (const auto& [a, b, t] : directed) {
        if (a > b) continue;  // each edge once, from its lower vertex
        const auto twin = std::lower_bound(directed.begin(), directed.end(), std::array<int, 3>{b, a, -1});
        if (twin == directed.end() || (*twin)[0] != b || (*twin)[1] != a) continue;
        if (normalOf(t).cross(normalOf((*twin)[2])).norm() < 1e-9) continue;  // coplanar: a diagonal
        const Eigen::Vector3d d = p[static_cast<std::size_t>(b)] - p[static_cast<std::size_t>(a)];
        if (!(d.norm() > 0)) continue;
        const btVector3 u = toBt(d.normalized());
        // Only the same direction (to the rounding) is merged: a cross product of nearly parallel edges turns
        // with either one far faster than they do.
        if (std::none_of(hullEdges.begin(), hullEdges.end(),
                         [&](const btVector3& e) { return e.cross(u).length() < 1e-14; }))
            hullEdges.push_back(u);
        if (hullEdges.size() > kMaxPieceEdges) return out;
    }
    out.edges = std::move(hullEdges);
    return out;
}

AxisDepth axisDepth(const btConvexHullShape& moving, const btTransform& tf, const PieceAxes& movingAxes,
                    const btConvexHullShape& fixed, const PieceAxes& fixedAxes, double depth) {
    double least = std::numeric_limits<double>::infinity();
    const bool whole = forEachSatAxis(moving, tf, movingAxes, fixed, fixedAxes, [&](const btVector3&, double gap) {
        least = std::min(least, -gap);
        return least > depth;  // shallow along this axis: no need for the rest
    });
    if (least <= depth) return AxisDepth::Shallow;
    return whole && least > depth + movingAxes.slack + fixedAxes.slack ? AxisDepth::Deep : AxisDepth::Unknown;
}

bool outsideAnEdge(const btConvexShape& piece, const btTransform& tf, const btConvexHullShape& triangle, double grow) {
    if (triangle.getNumPoints() != 3) return false;
    const btVector3* p = triangle.getUnscaledPoints();
    const btVector3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    if (n.length2() <= 0) return false;
    for (int e = 0; e < 3; ++e) {
        const btVector3& a = p[e];
        const btVector3& b = p[(e + 1) % 3];
        const btVector3& c = p[(e + 2) % 3];
        btVector3 out = (b - a).cross(n);
        if (out.dot(c - a) > 0) out = -out;
        const double len = out.length();
        if (len <= 0) continue;
        out /= len;
        const btVector3 local = out * tf.getBasis();
        const double down = out.dot(tf(piece.localGetSupportingVertexWithoutMargin(-local)));
        if (down > out.dot(a) + grow) return true;
    }
    return false;
}

bool vertexDeeper(const btConvexHullShape& shape, const btTransform& tf, const PieceAxes& axes, double depth) {
    if (!axes.complete) return false;
    depth += axes.slack;
    for (int k = 0; k < shape.getNumPoints(); ++k) {
        const btVector3 q = tf(shape.getUnscaledPoints()[k]);
        bool inside = true;
        for (const PieceAxis& a : axes.axes) {
            const double d = a.n.dot(q);
            if (!(d - a.lo > depth && a.hi - d > depth)) {
                inside = false;
                break;
            }
        }
        if (inside) return true;
    }
    return false;
}

}  // namespace unbolt::detail
