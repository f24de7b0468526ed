#pragma once
// The verdict on the original triangles: collision of the moving part's triangle mesh with the fixed parts'
// triangle meshes, independent of any convex pieces (FCL bounding-volume hierarchies, as OMPL.app uses).
#include <memory>

#include "core/Scene.h"

namespace unbolt {

/// Thread-safe triangle-mesh penetration queries. Surfaces that do not cross are valid. Where triangles
/// cross, each crossing pair gets a local depth: how far each triangle reaches behind the other within the
/// other's prism (the region over it along its normal), the smaller of the two (FCL's measure for a
/// triangle pair), and no more than the shortest translation that separates the two triangles (so on an
/// exact decomposition it never reads deeper than the pieces). "Behind" is the inside of a closed, outward
/// component; for an open shell either side counts (the smaller reach). Faces inside the part itself
/// (shared by touching pieces) are not its boundary and are left out. A pose is valid when no crossing pair
/// is deeper than the tolerance.
class TriangleChecker {
public:
    TriangleChecker(std::shared_ptr<const Scene> scene, double penetrationTolerance);
    ~TriangleChecker();
    TriangleChecker(const TriangleChecker&) = delete;
    TriangleChecker& operator=(const TriangleChecker&) = delete;

    /// Deepest local penetration over crossing triangle pairs (0 when the surfaces do not cross).
    double penetrationDepth(const Pose& pose) const;
    bool isValid(const Pose& pose) const { return penetrationDepth(pose) <= tolerance_; }
    /// A lower bound on the smallest distance between the moving part's triangles and the fixed parts'
    /// triangles (0 when they touch or cross), within a factor 1 + relativeError of it (FCL's early stop).
    double distance(const Pose& pose, double relativeError = 0.0) const;
    /// True when some triangle pair touches or crosses at `pose` (no tolerance).
    bool touches(const Pose& pose) const;
    /// Number of triangle pairs whose surfaces cross at `pose`.
    std::size_t crossingPairs(const Pose& pose) const;

    /// What the triangle pairs allow along a straight motion from `pose`: per unit of the motion parameter the
    /// part translates by `velocity` and turns at the constant world-frame angular velocity `angularVelocity`
    /// (rad per unit; slerp) about its moving rotation centre.
    struct Travel {
        double depth = 0.0;   ///< penetrationDepth(pose)
        double travel = 0.0;  ///< no pair is deeper than depthLimit for parameters in [0, travel] (0: no proof)
    };
    /// One pass over the triangle pairs within `searchRadius` (bounding-volume trees): the pose's depth, and
    /// how far the motion provably keeps every pair within `depthLimit`. Per pair and per separating axis u of
    /// the pair (both normals, the nine edge cross products): the pair's depth is at most its overlap along u
    /// (the penetration depth of two triangles is their overlap along one of those axes, and no more than along
    /// any direction), and the gap along a fixed u changes by at most (closing rate) s + (w_perp spin^2 / 2) s^2
    /// (the exact first-order rate of each vertex on the slerp, plus the curvature of its circle), so sliding
    /// along a face, even while turning, is bounded by the curvature instead of the top point speed. The best
    /// axis counts per pair, the smallest pair bound counts; pairs beyond searchRadius count as closing at the
    /// top point speed.
    Travel contactTravel(const Pose& pose, const Eigen::Vector3d& velocity, const Eigen::Vector3d& angularVelocity,
                         double searchRadius, double depthLimit) const;
    double penetrationTolerance() const { return tolerance_; }

    struct Impl;

private:
    std::shared_ptr<const Scene> scene_;
    double tolerance_;
    std::unique_ptr<Impl> impl_;
};

/// Local depth of two crossing triangles (see TriangleChecker). `aClosed` / `bClosed`: whether the
/// triangle belongs to a closed, outward component (then only its inside counts as behind it).
double trianglePairDepth(const std::array<Eigen::Vector3d, 3>& a, bool aClosed, const std::array<Eigen::Vector3d, 3>& b,
                         bool bClosed);

}  // namespace unbolt
