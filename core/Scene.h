#pragma once
// The scene model: rigid parts in assembled pose, one of them moves.
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/ConvexPiece.h"
#include "core/Mesh.h"

namespace unbolt {

/// How a part's pieces came about (what `info` reports).
struct PartReport {
    MeshRepair repair;                    ///< what the intake repaired
    std::size_t exactPieces = 0;          ///< convex closed components, used as they are
    std::size_t hacdPieces = 0;           ///< pieces of verified HACD decompositions
    std::size_t surfacePieces = 0;        ///< one flat piece per triangle (open shells, rejected decompositions)
    std::size_t rejectedDecompositions = 0;  ///< HACD results that failed the check and were replaced
    std::size_t skippedDecompositions = 0;   ///< components HACD was not run on (DecompositionSettings' rule)
    std::vector<std::string> notes;       ///< one line per rejected decomposition or open component
};

/// One rigid part: its triangle mesh (the ground truth: rendering, export, goal hulls, the final verdict)
/// and convex pieces (collision). A piece of 3 points is a flat surface piece (one triangle).
struct Part {
    std::string name;    ///< e.g. "0.obj" or "socket"
    std::string source;  ///< file it came from, or "built-in"
    Mesh mesh;
    std::vector<Mesh> objects;  ///< the mesh as read, one entry per file object (repaired); empty for built-ins
    std::vector<ConvexPiece> pieces;
    bool decomposed = false;  ///< true when some pieces came from an approximate (HACD) decomposition
    PartReport report;

    Aabb bounds() const;
};

/// Pose of the moving part relative to its assembled pose: x' = R (x - c) + c + t, where c is
/// Scene::rotationCenter(), the centre of the moving part's box along its principal axes (rotations turn the
/// part about itself).
struct Pose {
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

/// How far a point at most `radius` from the rotation centre moves along the interpolated motion a -> b
/// (linear translation, slerp): |translation| + angle x radius (exact for a pure translation).
inline double pointTravel(const Pose& a, const Pose& b, double radius) {
    return (b.translation - a.translation).norm() + a.rotation.angularDistance(b.rotation) * radius;
}

/// The constant world angular velocity of the slerp a -> b, per unit of its parameter (the shorter way).
inline Eigen::Vector3d angularVelocity(const Pose& a, const Pose& b) {
    Eigen::Quaterniond turn = b.rotation * a.rotation.conjugate();
    if (turn.w() < 0) turn.coeffs() = -turn.coeffs();
    const Eigen::AngleAxisd aa(turn.normalized());
    return aa.angle() * aa.axis();
}

/// The pose at t in [0, 1] of the straight motion a -> b (linear translation, slerp).
inline Pose interpolate(const Pose& a, const Pose& b, double t) {
    Pose p;
    p.translation = (1 - t) * a.translation + t * b.translation;
    p.rotation = a.rotation.slerp(t, b.rotation);
    return p;
}

/// A goal pose of the moving part (relative to its assembled pose, as Pose) and how close a state must come to
/// it: OMPL's GoalState threshold, in the state space's distance (SE(3): translation distance plus rotation
/// distance; R^3: translation distance).
struct GoalPose {
    Pose pose;
    /// OMPL's default goal threshold (ProblemDefinition::setStartAndGoalStates): the path ends on the pose.
    static constexpr double kDefaultTolerance = std::numeric_limits<double>::epsilon();
    double tolerance = kDefaultTolerance;
};

struct OmplAppSource;

/// One timed stage of loading a scene (what `info` and --log-level debug show).
struct LoadStage {
    std::string name;  ///< e.g. "read 1.obj", "tolerance", "pieces 1.obj"
    double seconds = 0.0;
    std::size_t triangles = 0;  ///< triangles the stage worked on
};

/// A two-part (or more) extraction problem: parts[0] moves, the others are fixed.
struct Scene {
    std::string name;
    std::string units = "mm";  ///< a label only: every default length is a fraction of scale()
    std::vector<Part> parts;   ///< parts[0] is the moving part
    bool rotationAllowed = false;
    std::optional<double> penetrationTolerance;  ///< absolute, in scene units; unset = default rule
    /// The default rule's tolerance derived from the assembly's own free travel at the start (see
    /// deriveTolerance in AssemblyFolder.h); used when penetrationTolerance is unset.
    std::optional<double> derivedTolerance;
    std::string toleranceRule;  ///< how derivedTolerance was found, one line (for `info`)
    std::vector<LoadStage> loadStages;  ///< how long each loading stage took (assembly folders)
    /// Whole disassembly: the parts that stay in place (scenario.json "fixed": a base, a housing), by name;
    /// every other part may come out.
    std::vector<std::string> fixedParts;
    /// Where the plan starts; unset: the assembled pose (identity), as an extraction does.
    std::optional<Pose> start;
    /// A goal pose; unset: the "disassembled" goal (DisassembledGoal.h).
    std::optional<GoalPose> goal;
    /// Bounds of the translation; unset: Assemble-Them-All's, from the parts' boxes (Problem.cpp).
    std::optional<Aabb> translationBounds;
    /// What an OMPL.app problem file gave beyond the scene (its frame, benchmark settings, planners); null for
    /// built-ins and assembly folders (OmplAppProblem.h).
    std::shared_ptr<const OmplAppSource> omplApp;

    const Part& moving() const { return parts.at(0); }
    /// Bounding box of every fixed part together.
    Aabb fixedBounds() const;
    /// Scene scale L: the largest extent of the assembly's bounding box.
    double scale() const;
    /// Rotation centre c of the moving part: the centre of its bounding box along the principal axes of its
    /// surface (area-weighted second moments of the triangles). It moves with the part (the same point of the
    /// part in any frame the assembly is exported in, unlike the axis-aligned box's centre) and is the
    /// centre of symmetry of a centrally symmetric part (a nut, a pin) whatever axes the solver picks, and the
    /// box centre of a part mirror-symmetric about its own axes (a key).
    /// O(triangles); callers on hot paths keep it.
    Eigen::Vector3d rotationCenter() const;
    /// Largest distance of a moving-part point (mesh vertex or piece point) from rotationCenter(): a
    /// rotation by angle a moves no point further than a * movingRadius().
    double movingRadius() const;
    /// Smallest thickness() over all solid convex pieces (4 or more points) of all parts; infinity when
    /// every piece is a flat surface piece.
    double thinnestPiece() const;
    /// Total number of convex pieces.
    std::size_t pieceCount() const;
    /// One line: each part's pieces and how they came about, e.g. "convex pieces of 0.obj: 1 exact; of
    /// 1.obj: 384 surface triangles" (built-in parts: exact by construction).
    std::string pieceSummary() const;
    /// Throws InputError when the scene cannot be used (fewer than two parts, a part without pieces...).
    void validate() const;
};

/// Applies `pose` (relative to assembled, about `center`) to a point.
inline Eigen::Vector3d applyPose(const Pose& pose, const Eigen::Vector3d& center, const Eigen::Vector3d& p) {
    return pose.rotation * (p - center) + center + pose.translation;
}

}  // namespace unbolt
