#include "core/MeshQueries.h"

#include <limits>

namespace unbolt {

bool MeshQueries::inside(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d dir = Eigen::Vector3d(0.5773502691896258, 0.5772502691896258, 0.5774502691896258).normalized();
    int crossings = 0;
    for (const auto& t : mesh_.triangles) {
        // Moller-Trumbore ray/triangle intersection.
        const Eigen::Vector3d& a = mesh_.vertices[t[0]];
        const Eigen::Vector3d e1 = mesh_.vertices[t[1]] - a, e2 = mesh_.vertices[t[2]] - a;
        const Eigen::Vector3d h = dir.cross(e2);
        const double det = e1.dot(h);
        if (std::abs(det) < 1e-300) continue;
        const double inv = 1.0 / det;
        const Eigen::Vector3d s = p - a;
        const double u = inv * s.dot(h);
        if (u < 0 || u > 1) continue;
        const Eigen::Vector3d q = s.cross(e1);
        const double v = inv * dir.dot(q);
        if (v < 0 || u + v > 1) continue;
        if (inv * e2.dot(q) > 0) ++crossings;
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
}  // namespace

double MeshQueries::surfaceDistance(const Eigen::Vector3d& p) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : mesh_.triangles)
        best = std::min(best, (p - closestOnTriangle(p, mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]])).squaredNorm());
    return std::sqrt(best);
}

}  // namespace unbolt
