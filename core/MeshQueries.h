#pragma once
// Point queries against a closed triangle mesh (used to check convex decompositions and to find a part's
// internal faces), over a bounding-box hierarchy of its triangles.
#include <vector>

#include "core/Mesh.h"

namespace unbolt {

/// Inside/outside and surface distance for points against one closed mesh. The constructor builds an
/// axis-aligned bounding-box tree over the triangles (median splits, O(T log T)); each query visits only
/// the boxes the ray or the distance bound reaches, O(log T) for a typical mesh, and gives exactly what a
/// test of every triangle gives (the boxes are padded above rounding).
class MeshQueries {
public:
    explicit MeshQueries(const Mesh& mesh);
    /// Ray-parity inside test (ray in a fixed generic direction).
    bool inside(const Eigen::Vector3d& p) const;
    /// Distance from p to the nearest point of the surface.
    double surfaceDistance(const Eigen::Vector3d& p) const;

private:
    struct Node {
        Aabb box;
        int left = -1, right = -1;  ///< children; -1 for a leaf
        int begin = 0, end = 0;     ///< a leaf's range in order_
    };
    int build(int begin, int end, std::vector<Eigen::Vector3d>& centroids);

    const Mesh* mesh_;
    std::vector<int> order_;  ///< triangle indices, grouped by leaf
    std::vector<Node> nodes_;
    double pad_ = 0.0;
};

}  // namespace unbolt
