#pragma once
// Collision queries of the moving part against the fixed parts (Bullet, double precision, margins 0).
#include <atomic>
#include <memory>

#include "core/Scene.h"

namespace unbolt {

/// Thread-safe penetration queries. Fixed pieces live in a bounding-volume tree (boxes and slabs along the
/// pieces' mean normal, CollisionChecker.cpp), the moving part's pieces in another in the moving part's frame;
/// each query descends both at once (node pairs), culls candidate piece pairs with the nodes' boxes and slabs
/// and both pieces' face normals, and runs GJK (and EPA on overlap) directly on each candidate pair.
class CollisionChecker {
public:
    /// `penetrationTolerance` (> 0, scene units): pairs penetrating less than this count as touching.
    CollisionChecker(std::shared_ptr<const Scene> scene, double penetrationTolerance);
    /// The same scene and collision structures as `structures` (shared, not rebuilt), another tolerance.
    CollisionChecker(const CollisionChecker& structures, double penetrationTolerance);
    ~CollisionChecker();
    CollisionChecker(const CollisionChecker&) = delete;
    CollisionChecker& operator=(const CollisionChecker&) = delete;

    /// True when no piece pair penetrates deeper than the tolerance. (Groups of pieces whose box or slab the
    /// moving piece overlaps by less than the tolerance are not examined: a shorter translation separates them.)
    bool isValid(const Pose& pose) const;
    /// Deepest penetration over all piece pairs (0 when every pair is separated or touching).
    double penetrationDepth(const Pose& pose) const;
    /// Smallest distance between the moving part and the fixed parts' pieces, negative on penetration
    /// (minus the deepest depth). Only pairs whose AABBs are within `searchRadius` are examined;
    /// returns +searchRadius when none are.
    double signedDistance(const Pose& pose, double searchRadius) const;
    /// Like signedDistance, but stops at the first pair penetrating deeper than the tolerance and
    /// returns minus that depth (the caller only needs to know the pose is invalid).
    double clearance(const Pose& pose, double searchRadius) const;
    /// How far the moving part can translate along the unit direction `dir` from `pose` before any
    /// pair could penetrate: min over pairs within `searchRadius` of gap / approach rate (the gap between
    /// convex sets is convex along a translation, so this bound is conservative). Pairs moving apart or
    /// parallel do not limit it; nothing near gives `searchRadius`. A group of flat pieces lying in a slab the
    /// piece is in front of limits it by the slab gap / approach rate instead (also conservative). A tolerated contact gives 0; a pair
    /// deeper than the tolerance gives a negative value.
    double freeTravel(const Pose& pose, const Eigen::Vector3d& dir, double searchRadius) const;
    /// How far (in the motion's parameter) the moving part can go from `pose` along a straight motion, one unit
    /// of which translates it by `velocity` and turns it by `spin` radians (slerp: a constant rate about the
    /// rotation centre), with no pair ever deeper than `depthLimit` (<= the tolerance) on the way. Per pair:
    /// (signed distance + depthLimit) / closing rate, the rate being the approach speed along the pair's normal
    /// (the signed distance of two convex sets is convex along a translation, so the bound is sound, and exact
    /// for a face sliding on a face: closing rate 0, no limit) plus spin x the piece's radius. Pairs beyond
    /// `searchRadius` give (searchRadius + depthLimit) / (top point speed). Negative (minus the depth) when a pair
    /// is deeper than the tolerance.
    double contactTravel(const Pose& pose, const Eigen::Vector3d& velocity, double spin, double searchRadius,
                         double depthLimit) const;
    /// The same for a turn given as an angular velocity (world frame, radians per unit of the parameter, about
    /// the rotation centre): a point then moves at most spin x its distance from the turn's axis, not from the
    /// centre (a key turned about its own axis: several times fewer steps).
    double contactTravel(const Pose& pose, const Eigen::Vector3d& velocity, const Eigen::Vector3d& angularVelocity,
                         double searchRadius, double depthLimit) const;

    double penetrationTolerance() const { return tolerance_; }
    const Scene& scene() const { return *scene_; }
    std::shared_ptr<const Scene> scenePtr() const { return scene_; }
    /// Number of isValid/penetrationDepth queries answered so far (all threads).
    std::uint64_t queryCount() const { return queries_.load(std::memory_order_relaxed); }
    /// Counts `n` queries answered for this scene by another collision model (the FCL reference planners), so
    /// that budgets in checks (`--max-checks`) and the reported check counts cover them.
    void countQueries(std::uint64_t n) const { queries_.fetch_add(n, std::memory_order_relaxed); }

    struct Impl;

private:
    /// bodyAxis: the turn's unit axis in the part's frame, or null (then a point's distance from the centre).
    double contactTravel(const Pose& pose, const Eigen::Vector3d& velocity, double spin, const Eigen::Vector3d* bodyAxis,
                         double searchRadius, double depthLimit) const;

    std::shared_ptr<const Scene> scene_;
    double tolerance_;
    std::shared_ptr<const Impl> impl_;
    mutable std::atomic<std::uint64_t> queries_{0};
};

}  // namespace unbolt
