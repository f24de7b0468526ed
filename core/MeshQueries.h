#pragma once
// Point queries against a closed triangle mesh (used to check convex decompositions).
#include <vector>

#include "core/Mesh.h"

namespace unbolt {

/// Inside/outside and surface distance for points against one closed mesh (brute force over triangles).
class MeshQueries {
public:
    explicit MeshQueries(const Mesh& mesh) : mesh_(mesh) {}
    /// Ray-parity inside test (ray in a fixed generic direction).
    bool inside(const Eigen::Vector3d& p) const;
    /// Distance from p to the nearest point of the surface.
    double surfaceDistance(const Eigen::Vector3d& p) const;

private:
    const Mesh& mesh_;
};

}  // namespace unbolt
