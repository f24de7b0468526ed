#pragma once
// A perspective camera that frames a box and looks across the extraction direction.
#include <Eigen/Core>

#include "core/Mesh.h"

namespace unbolt::render {

struct Camera {
    Eigen::Vector3d eye = Eigen::Vector3d(0, -1, 0), target = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::UnitZ();
    double fovYDegrees = 30.0;
    double zNear = 0.01, zFar = 100.0;

    /// Frames `focus` (the whole box visible at `aspect` = width / height) seen from a direction mostly
    /// perpendicular to `extraction` (the passage's axis) and slightly from above, so the passage and the part
    /// sliding along it are seen from the side rather than end-on. A zero `extraction` is taken as +z.
    static Camera framing(const Aabb& focus, const Eigen::Vector3d& extraction, double aspect);

    /// Column-major 4x4 matrices for glLoadMatrixd.
    Eigen::Matrix4d view() const;
    Eigen::Matrix4d projection(double aspect) const;
};

}  // namespace unbolt::render
