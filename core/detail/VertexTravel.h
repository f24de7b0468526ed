#pragma once
// Private to core/: contactTravel's bound for a pair with a flat (surface) piece, from each vertex's own motion.
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <LinearMath/btTransform.h>

namespace unbolt::detail {

/// A straight motion of the moving part in world coordinates, per unit of its parameter: its rotation centre
/// (`centre` at the query's pose) translates by `v`, the part turns at the constant angular velocity
/// `spin` x `axis` (unit) about it.
struct WorldMotion {
    btVector3 v, axis, centre;
    double spin = 0.0;
};

/// How far (in the motion's parameter) the pair of hulls (the moving one placed by `tf`, the fixed one in world
/// coordinates) provably stays no deeper than `limit`, by the gap along each unit direction of `axes` (fixed in the
/// world): the best of them, -1 when none proves anything at s = 0. The pair's depth is at most its overlap along
/// any direction u, and the moving hull's extent along u is a vertex's: vertex i at offset o_i from the centre
/// moves at v + w x o_i at s = 0 and on a circle of radius |o_i across the axis| about it, so its projection on u
/// falls at most at -u.(v + w x o_i) s + |o_i across| |u across| spin^2 s^2 / 2. A face sliding on a face is bounded
/// by that curvature alone, and a contact whose point moves away is not bounded to first order, where the
/// per-pair rate -n.v + spin r |n x w^| charges every point the part's farthest speed.
double vertexTravel(const btConvexHullShape& moving, const btTransform& tf, const btConvexHullShape& fixed,
                    const WorldMotion& motion, const btVector3* axes, int count, double limit);

/// The unit normal of a flat (three-point) hull in its own frame; zero for any other or a degenerate one.
btVector3 flatNormal(const btConvexHullShape& hull);

}  // namespace unbolt::detail
