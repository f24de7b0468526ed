#pragma once
// The scene model: rigid parts in assembled pose, one of them moves.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/ConvexPiece.h"
#include "core/Mesh.h"

namespace unbolt {

/// One rigid part: a closed triangle mesh (rendering, export, goal hulls) and convex pieces (collision).
struct Part {
    std::string name;    ///< e.g. "0.obj" or "socket"
    std::string source;  ///< file it came from, or "built-in"
    Mesh mesh;
    std::vector<ConvexPiece> pieces;
    bool decomposed = false;  ///< true when the pieces came from an approximate (HACD) decomposition

    Aabb bounds() const;
};

/// Pose of the moving part relative to its assembled pose: x' = R (x - c) + c + t, where c is the
/// centre of the moving part's assembled bounding box (rotations turn the part about itself).
struct Pose {
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

/// A two-part (or more) extraction problem: parts[0] moves, the others are fixed.
struct Scene {
    std::string name;
    std::string units = "mm";  ///< a label only: every default length is a fraction of scale()
    std::vector<Part> parts;   ///< parts[0] is the moving part
    bool rotationAllowed = false;
    std::optional<double> penetrationTolerance;  ///< absolute, in scene units; unset = default rule

    const Part& moving() const { return parts.at(0); }
    /// Bounding box of every fixed part together.
    Aabb fixedBounds() const;
    /// Scene scale L: the largest extent of the assembly's bounding box.
    double scale() const;
    /// Rotation centre c of the moving part (centre of its assembled bounding box).
    Eigen::Vector3d rotationCenter() const { return moving().bounds().center(); }
    /// Largest distance of a moving-part point (mesh vertex or piece point) from rotationCenter(): a
    /// rotation by angle a moves no point further than a * movingRadius().
    double movingRadius() const;
    /// Smallest thickness() over all convex pieces of all parts.
    double thinnestPiece() const;
    /// Total number of convex pieces.
    std::size_t pieceCount() const;
    /// Throws InputError when the scene cannot be used (fewer than two parts, a part without pieces...).
    void validate() const;
};

/// Applies `pose` (relative to assembled, about `center`) to a point.
inline Eigen::Vector3d applyPose(const Pose& pose, const Eigen::Vector3d& center, const Eigen::Vector3d& p) {
    return pose.rotation * (p - center) + center + pose.translation;
}

}  // namespace unbolt
