#include "core/MeshQueries.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace unbolt {

namespace {
constexpr int kLeafSize = 4;
const Eigen::Vector3d kRay =
    Eigen::Vector3d(0.5773502691896258, 0.5772502691896258, 0.5774502691896258).normalized();
}  // namespace

MeshQueries::MeshQueries(const Mesh& mesh) : mesh_(&mesh) {
    const std::size_t n = mesh.triangles.size();
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0);
    std::vector<Eigen::Vector3d> centroids(n);
    for (std::size_t f = 0; f < n; ++f) {
        const auto& t = mesh.triangles[f];
        centroids[f] = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    }
    const Aabb all = mesh.bounds();
    // Boxes grow by far more than the rounding of a box or ray test, far less than anything geometric.
    pad_ = all.empty() ? 0.0 : 1e-9 * std::max(all.largestExtent(), std::max(all.min.cwiseAbs().maxCoeff(), all.max.cwiseAbs().maxCoeff()));
    nodes_.reserve(n > 0 ? 2 * (n / kLeafSize + 1) : 1);
    if (n > 0) build(0, static_cast<int>(n), centroids);
}

int MeshQueries::build(int begin, int end, std::vector<Eigen::Vector3d>& centroids) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Aabb box, centres;
    for (int i = begin; i < end; ++i) {
        const auto& t = mesh_->triangles[order_[i]];
        for (int k : t) box.add(mesh_->vertices[k]);
        centres.add(centroids[order_[i]]);
    }
    box.min.array() -= pad_;
    box.max.array() += pad_;
    nodes_[index].box = box;
    if (end - begin <= kLeafSize) {
        nodes_[index].begin = begin;
        nodes_[index].end = end;
        return index;
    }
    int axis = 0;
    centres.size().maxCoeff(&axis);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
    const int left = build(begin, mid, centroids);
    const int right = build(mid, end, centroids);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
}

bool MeshQueries::inside(const Eigen::Vector3d& p) const {
    if (nodes_.empty()) return false;
    const Eigen::Vector3d inv = kRay.cwiseInverse();
    int crossings = 0;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        // Slab test of the ray p + s kRay, s >= 0 (kRay has no zero component).
        const Eigen::Vector3d t0 = (node.box.min - p).cwiseProduct(inv), t1 = (node.box.max - p).cwiseProduct(inv);
        const double enter = t0.cwiseMin(t1).maxCoeff(), leave = t0.cwiseMax(t1).minCoeff();
        if (leave < 0 || enter > leave) continue;
        if (node.left >= 0) {
            stack[top++] = node.left;
            stack[top++] = node.right;
            continue;
        }
        for (int i = node.begin; i < node.end; ++i) {
            // Moller-Trumbore ray/triangle intersection.
            const auto& t = mesh_->triangles[order_[i]];
            const Eigen::Vector3d& a = mesh_->vertices[t[0]];
            const Eigen::Vector3d e1 = mesh_->vertices[t[1]] - a, e2 = mesh_->vertices[t[2]] - a;
            const Eigen::Vector3d h = kRay.cross(e2);
            const double det = e1.dot(h);
            if (std::abs(det) < 1e-300) continue;
            const double invDet = 1.0 / det;
            const Eigen::Vector3d s = p - a;
            const double u = invDet * s.dot(h);
            if (u < 0 || u > 1) continue;
            const Eigen::Vector3d q = s.cross(e1);
            const double v = invDet * kRay.dot(q);
            if (v < 0 || u + v > 1) continue;
            if (invDet * e2.dot(q) > 0) ++crossings;
        }
    }
    return crossings % 2 == 1;
}

namespace {
// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c) {
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

double boxDistance2(const Aabb& box, const Eigen::Vector3d& p) {
    return (box.min - p).cwiseMax(p - box.max).cwiseMax(0.0).squaredNorm();
}
}  // namespace

double MeshQueries::surfaceDistance(const Eigen::Vector3d& p) const {
    double best = std::numeric_limits<double>::infinity();
    if (nodes_.empty()) return best;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (boxDistance2(node.box, p) > best) continue;
        if (node.left >= 0) {
            // Nearer child last, so it is searched first and tightens the bound.
            const double dl = boxDistance2(nodes_[node.left].box, p), dr = boxDistance2(nodes_[node.right].box, p);
            stack[top++] = dl < dr ? node.right : node.left;
            stack[top++] = dl < dr ? node.left : node.right;
            continue;
        }
        for (int i = node.begin; i < node.end; ++i) {
            const auto& t = mesh_->triangles[order_[i]];
            best = std::min(best, (p - closestOnTriangle(p, mesh_->vertices[t[0]], mesh_->vertices[t[1]],
                                                         mesh_->vertices[t[2]])).squaredNorm());
        }
    }
    return std::sqrt(best);
}

}  // namespace unbolt
