#pragma once
// Private to core/: Bullet shapes for convex pieces (never included from public headers).
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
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

/// GJK's starting direction: from shape a's origin to shape b's (any direction when they coincide).
inline btVector3 gjkGuess(const btTransform& ta, const btTransform& tb) {
    const btVector3 guess = tb.getOrigin() - ta.getOrigin();
    return guess.length2() < 1e-300 ? btVector3(1, 0, 0) : guess;
}

/// GJK distance of one convex pair: true when separated (result.distance, result.normal set).
inline bool pairDistance(const btConvexShape& a, const btTransform& ta, const btConvexShape& b, const btTransform& tb,
                         btGjkEpaSolver2::sResults& result) {
    return btGjkEpaSolver2::Distance(&a, ta, &b, tb, gjkGuess(ta, tb), result);
}

/// EPA depth of a pair GJK found overlapping (0 when EPA fails: the shapes only touch).
inline double overlapDepth(const btConvexShape& a, const btTransform& ta, const btConvexShape& b, const btTransform& tb) {
    btGjkEpaSolver2::sResults result;
    if (btGjkEpaSolver2::Penetration(&a, ta, &b, tb, gjkGuess(ta, tb), result, false))
        return std::max(0.0, -static_cast<double>(result.distance));
    return 0.0;
}

/// Penetration depth of one convex pair (0 when separated or touching): GJK, then EPA on overlap.
inline double pairDepth(const btConvexShape& a, const btTransform& ta, const btConvexShape& b, const btTransform& tb) {
    btGjkEpaSolver2::sResults result;
    return pairDistance(a, ta, b, tb, result) ? 0.0 : overlapDepth(a, ta, b, tb);
}

}  // namespace unbolt::detail
