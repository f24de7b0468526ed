#include "core/detail/PieceTree.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>

namespace unbolt::detail {

void PieceTree::build(const std::vector<std::unique_ptr<btConvexHullShape>>& shapes) {
    shapes_ = &shapes;
    nodes_.clear();
    std::vector<int> order(shapes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    centroids_.resize(shapes.size());
    normals_.resize(shapes.size());
    units_.resize(shapes.size());
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        const btConvexHullShape& s = *shapes[i];
        btVector3 c(0, 0, 0);
        for (int k = 0; k < s.getNumPoints(); ++k) c += s.getUnscaledPoints()[k];
        centroids_[i] = c / std::max(1, s.getNumPoints());
        // Twice the area-weighted normal of a flat piece; a solid's faces sum to zero, so none.
        normals_[i] = s.getNumPoints() == 3 ? (s.getUnscaledPoints()[1] - s.getUnscaledPoints()[0])
                                                  .cross(s.getUnscaledPoints()[2] - s.getUnscaledPoints()[0])
                                            : btVector3(0, 0, 0);
        units_[i] = normals_[i].length2() > 0 ? normals_[i].normalized() : btVector3(0, 0, 0);
    }
    // Facets: flat pieces in one plane (unit normal and offset equal to ~1e-9 of the pieces' extent).
    facet_.assign(shapes.size(), -1);
    {
        double extent = 0;
        for (std::size_t i = 0; i < shapes.size(); ++i) extent = std::max(extent, centroids_[i].length());
        const double q = 1e-9 * std::max(1.0, extent);
        std::map<std::array<long long, 4>, int> ids;
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            if (units_[i].isZero()) continue;
            const btVector3& n = units_[i];
            const double d = n.dot(shapes[i]->getUnscaledPoints()[0]);
            const std::array<long long, 4> key{std::llround(n.x() / 1e-9), std::llround(n.y() / 1e-9),
                                               std::llround(n.z() / 1e-9), std::llround(d / q)};
            facet_[i] = ids.emplace(key, static_cast<int>(ids.size())).first->second;
        }
        stamp_.assign(ids.size() + 1, -1);
    }
    nodes_.reserve(2 * shapes.size());
    if (!shapes.empty()) build(order, 0, static_cast<int>(order.size()));
}

int PieceTree::build(std::vector<int>& order, int begin, int end) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    btVector3 lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300), cmin = lo, cmax = hi, normal(0, 0, 0);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    double count = 0;
    for (int i = begin; i < end; ++i) {
        const btConvexHullShape& s = *(*shapes_)[static_cast<std::size_t>(order[i])];
        for (int k = 0; k < s.getNumPoints(); ++k) {
            const btVector3& p = s.getUnscaledPoints()[k];
            lo.setMin(p);
            hi.setMax(p);
            const Eigen::Vector3d e(p.x(), p.y(), p.z());
            sum += e;
            second += e * e.transpose();
            count += 1;
        }
        cmin.setMin(centroids_[order[i]]);
        cmax.setMax(centroids_[order[i]]);
        normal += normals_[order[i]];
    }
    Node node;
    node.min = lo;
    node.max = hi;
    // The slabs: the mean normal's (flat groups), then, for an inner node, its points' principal axes
    // (skipped when within ~2.6 degrees of a coordinate axis: the box already bounds that way).
    std::vector<btVector3> axes;
    if (normal.length2() > 0) axes.push_back(normal.normalized());
    node.exactSlabs = static_cast<int>(axes.size());
    if (end - begin > 1 && count > 1) {
        const Eigen::Vector3d mean = sum / count;
        const Eigen::Matrix3d cov = second / count - mean * mean.transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
        eig.computeDirect(cov);
        for (int a = 0; a < 3; ++a) {
            const Eigen::Vector3d v = eig.eigenvectors().col(a).normalized();
            if (!v.allFinite() || v.cwiseAbs().maxCoeff() > 0.999) continue;
            axes.emplace_back(v.x(), v.y(), v.z());
        }
    }
    for (const btVector3& axis : axes) {
        if (node.slabCount == static_cast<int>(node.slabs.size())) break;
        Slab& slab = node.slabs[static_cast<std::size_t>(node.slabCount++)];
        slab.normal = axis;
        slab.lo = 1e300;
        slab.hi = -1e300;
        for (int i = begin; i < end; ++i) {
            const btConvexHullShape& s = *(*shapes_)[static_cast<std::size_t>(order[i])];
            for (int k = 0; k < s.getNumPoints(); ++k) {
                const double d = axis.dot(s.getUnscaledPoints()[k]);
                slab.lo = std::min(slab.lo, d);
                slab.hi = std::max(slab.hi, d);
            }
        }
    }
    if (end - begin == 1) {
        node.piece = order[begin];
        nodes_[index] = node;
        return index;
    }
    // Split at the median along the coordinate axis, or the normal component, whose halves lie in the
    // thinnest slabs (thickness along each half's mean normal, over the centroids; the widest centroid
    // axis when no half has a normal): a wall's coplanar triangles (one facet column of a CAD cylinder,
    // all its rings) stay together and are skipped as one flat slab.
    const int mid = begin + (end - begin) / 2;
    auto slab = [&](int from, int to) {
        btVector3 n(0, 0, 0);
        double area = 0;
        for (int i = from; i < to; ++i) {
            n += normals_[order[i]];
            area += normals_[order[i]].length();
        }
        if (n.length() <= 0.5 * area) return 1e300;  // facing every way: no useful slab
        n.normalize();
        double a = 1e300, b = -1e300;
        for (int i = from; i < to; ++i) {
            const double d = n.dot(centroids_[order[i]]);
            a = std::min(a, d);
            b = std::max(b, d);
        }
        return b - a;
    };
    const btVector3 spread = cmax - cmin;
    // A split through a facet (a CAD wall's coplanar triangles, one column of a cylinder over all its rings)
    // costs more: the facet is skipped as one flat slab only while it stays in one node.
    auto cutFraction = [&](std::vector<int>& ord, int from, int m, int to) {
        ++stampRound_;
        for (int i = from; i < m; ++i)
            if (facet_[ord[i]] >= 0) stamp_[facet_[ord[i]]] = stampRound_;
        int cut = 0;
        for (int i = m; i < to; ++i) cut += facet_[ord[i]] >= 0 && stamp_[facet_[ord[i]]] == stampRound_;
        return static_cast<double>(cut) / (to - m);
    };
    int best = spread.maxAxis();
    double thinnest = 1e300;  // no split better than facing every way: the widest centroid axis
    for (int k = 0; k < 6; ++k) {
        const std::vector<btVector3>& key = k < 3 ? centroids_ : units_;
        const int axis = k % 3;
        std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                         [&](int a, int b) { return key[a][axis] < key[b][axis]; });
        // (Cutting across a node at least twice as long that way as it is wide is allowed: a long bore's walls.)
        const bool elongated = k < 3 && spread[axis] >= 2.0 * std::max(spread[(axis + 1) % 3], spread[(axis + 2) % 3]);
        const double cut = elongated ? 0.0 : cutFraction(order, begin, mid, end);
        const double thick = cut > 0.5 ? 1e300 * (1.0 + cut) : std::max(slab(begin, mid), slab(mid, end)) * (1.0 + cut);
        if (thick < thinnest) {
            thinnest = thick;
            best = k;
        }
    }
    const std::vector<btVector3>& key = best < 3 ? centroids_ : units_;
    const int axis = best % 3;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](int a, int b) { return key[a][axis] < key[b][axis]; });
    node.left = build(order, begin, mid);
    node.right = build(order, mid, end);
    nodes_[index] = node;
    return index;
}

}  // namespace unbolt::detail
