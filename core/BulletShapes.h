#pragma once
// Private to core/: Bullet shapes for convex pieces (never included from public headers).
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <LinearMath/btTransform.h>

#include <memory>
#include <vector>

#include "core/Scene.h"

namespace unbolt::detail {

inline btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d toEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

/// A convex hull shape with zero margin.
inline std::unique_ptr<btConvexHullShape> makeHullShape(const std::vector<Eigen::Vector3d>& points) {
    auto shape = std::make_unique<btConvexHullShape>();
    for (const auto& p : points) shape->addPoint(toBt(p), false);
    shape->setMargin(0.0);
    shape->recalcLocalAabb();
    return shape;
}

/// World transform of the moving part at `pose`: x' = R (x - c) + c + t.
inline btTransform movingTransform(const Pose& pose, const Eigen::Vector3d& center) {
    const Eigen::Quaterniond& q = pose.rotation;
    btTransform tf;
    tf.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    const Eigen::Vector3d origin = center + pose.translation - q * center;
    tf.setOrigin(toBt(origin));
    return tf;
}

}  // namespace unbolt::detail
