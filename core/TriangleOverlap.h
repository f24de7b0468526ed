#pragma once
// Triangle-level interference of two meshes, independent of any convex decomposition.
#include "core/Mesh.h"

namespace unbolt {

/// Largest separating-axis overlap over all triangle pairs of `a` and `b` (AABB-culled), i.e. how far
/// the surfaces cross; 0 when no pair of triangles intersects by more than touching.
double triangleOverlapDepth(const Mesh& a, const Mesh& b);

}  // namespace unbolt
