#include "tools/render/Camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace unbolt::render {

Camera Camera::framing(const Aabb& focus, const Eigen::Vector3d& extraction, double aspect) {
    Camera c;
    const Eigen::Vector3d d = extraction.norm() > 0 ? Eigen::Vector3d(extraction.normalized()) : Eigen::Vector3d::UnitZ();
    // A three-quarter view with the passage's axis nearly in the image plane.
    Eigen::Vector3d view = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& pref : {Eigen::Vector3d(0.55, -0.75, 0.45), Eigen::Vector3d(0.75, 0.45, -0.55)}) {
        const Eigen::Vector3d p = pref.normalized();
        view = p - 0.85 * p.dot(d) * d;
        if (view.norm() > 0.3) break;
    }
    view.normalize();
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(view) * view;
    if (up.norm() < 0.2) up = Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY().dot(view) * view;
    c.up = up.normalized();
    const double radius = std::max(0.5 * focus.size().norm(), 1e-9);
    const double halfFov = 0.5 * c.fovYDegrees * M_PI / 180.0;
    const double halfFovMin = std::atan(std::tan(halfFov) * std::min(1.0, aspect));
    const double dist = 1.08 * radius / std::sin(halfFovMin);
    c.target = focus.center();
    c.eye = c.target + dist * view;
    c.zNear = std::max(dist - 1.5 * radius, 1e-3 * dist);
    c.zFar = dist + 1.5 * radius;
    return c;
}

Eigen::Matrix4d Camera::view() const {
    const Eigen::Vector3d f = (target - eye).normalized();
    const Eigen::Vector3d s = f.cross(up).normalized();
    const Eigen::Vector3d u = s.cross(f);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = s.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -s.dot(eye);
    m(1, 3) = -u.dot(eye);
    m(2, 3) = f.dot(eye);
    return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
    const double t = 1.0 / std::tan(0.5 * fovYDegrees * M_PI / 180.0);
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 0) = t / aspect;
    m(1, 1) = t;
    m(2, 2) = (zFar + zNear) / (zNear - zFar);
    m(2, 3) = 2.0 * zFar * zNear / (zNear - zFar);
    m(3, 2) = -1.0;
    return m;
}

}  // namespace unbolt::render
