#include "core/TriangleOverlap.h"

#include <BulletCollision/BroadphaseCollision/btDbvt.h>

#include <array>
#include <limits>

namespace unbolt {

namespace {
using Tri = std::array<Eigen::Vector3d, 3>;

/// Overlap of the two triangles' projections on `axis` (negative = a gap: they are separated).
double overlapOn(const Tri& a, const Tri& b, const Eigen::Vector3d& axis) {
    double alo = std::numeric_limits<double>::infinity(), ahi = -alo, blo = alo, bhi = -alo;
    for (const auto& p : a) {
        const double d = axis.dot(p);
        alo = std::min(alo, d);
        ahi = std::max(ahi, d);
    }
    for (const auto& p : b) {
        const double d = axis.dot(p);
        blo = std::min(blo, d);
        bhi = std::max(bhi, d);
    }
    return std::min(ahi, bhi) - std::max(alo, blo);
}

/// Separating axis test for two triangles: the smallest overlap over the 11 candidate axes
/// (two normals and nine edge cross products); <= 0 means the triangles do not cross.
double triangleOverlap(const Tri& a, const Tri& b) {
    std::array<Eigen::Vector3d, 11> axes;
    int n = 0;
    const Eigen::Vector3d na = (a[1] - a[0]).cross(a[2] - a[0]);
    const Eigen::Vector3d nb = (b[1] - b[0]).cross(b[2] - b[0]);
    axes[n++] = na;
    axes[n++] = nb;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) axes[n++] = (a[(i + 1) % 3] - a[i]).cross(b[(j + 1) % 3] - b[j]);
    double smallest = std::numeric_limits<double>::infinity();
    for (auto& axis : axes) {
        const double len = axis.norm();
        if (len < 1e-12 * (na.norm() + nb.norm() + 1e-300)) continue;  // parallel edges: no new axis
        smallest = std::min(smallest, overlapOn(a, b, axis / len));
        if (smallest <= 0) return smallest;
    }
    return smallest;
}
}  // namespace

double triangleOverlapDepth(const Mesh& a, const Mesh& b) {
    btDbvt tree;
    for (std::size_t i = 0; i < b.triangles.size(); ++i) {
        Aabb box;
        for (int k : b.triangles[i]) box.add(b.vertices[k]);
        tree.insert(btDbvtVolume::FromMM(btVector3(box.min.x(), box.min.y(), box.min.z()),
                                         btVector3(box.max.x(), box.max.y(), box.max.z())),
                    reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
    }
    struct Collector : btDbvt::ICollide {
        std::vector<int> hits;
        void Process(const btDbvtNode* leaf) override {
            hits.push_back(static_cast<int>(reinterpret_cast<std::intptr_t>(leaf->data)));
        }
    } collector;
    double deepest = 0.0;
    for (const auto& ta : a.triangles) {
        const Tri triA{a.vertices[ta[0]], a.vertices[ta[1]], a.vertices[ta[2]]};
        Aabb box;
        for (const auto& p : triA) box.add(p);
        collector.hits.clear();
        tree.collideTV(tree.m_root,
                       btDbvtVolume::FromMM(btVector3(box.min.x(), box.min.y(), box.min.z()),
                                            btVector3(box.max.x(), box.max.y(), box.max.z())),
                       collector);
        for (int j : collector.hits) {
            const auto& tb = b.triangles[j];
            const Tri triB{b.vertices[tb[0]], b.vertices[tb[1]], b.vertices[tb[2]]};
            deepest = std::max(deepest, triangleOverlap(triA, triB));
        }
    }
    tree.clear();
    return deepest;
}

}  // namespace unbolt
