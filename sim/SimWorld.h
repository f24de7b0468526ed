#pragma once
// Bullet dynamics world of an extraction problem: fixed parts static, the moving part a dynamic rigid body made
// of its convex pieces, no gravity, no friction, no sleeping, continuous collision detection.
//
// Units. Internally every length is divided by the scene scale L and the moving part has unit mass, so the same
// assembly in millimetres and in metres runs the same simulation. The public API speaks scene units: poses in
// scene units, forces in (unit mass) x (scene length) / s^2, torques in (unit mass) x (scene length)^2 / s^2.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/Problem.h"

namespace unbolt::sim {

struct SimOptions {
    double dt = 1e-3;             ///< simulation time step (s)
    int frameSkip = 100;          ///< steps per frame (one action of BK-RRT / BFS)
    double pushFraction = 0.05;   ///< free-space displacement of one default push frame from rest, fraction of L
    double pushAngle = 0.1;       ///< SE(3): free rotation of one default torque frame from rest (rad)
    double marginFraction = 0.1;  ///< collision margin of every convex piece, fraction of the penetration tolerance
    /// Contact points are dropped once the pieces drift this x the penetration tolerance apart (or sideways);
    /// 0 = Bullet's global default (0.02 L, far above sub-millimetre clearances: stale points blocked motions).
    double breakingFraction = 10.0;
    double breakingFloor = 1e-3;  ///< ... but at least this x L (a step must find its contacts before it reaches them)
                                  ///< (Bullet dynamics is unstable at margin 0; the margin eats 2x this of the gap)
    int solverIterations = 50;    ///< sequential-impulse solver iterations per step
    double erp = 0.8;             ///< split-impulse error reduction of penetrations per step
    double blowupSpeed = 1e3;     ///< speed (L/s) beyond which the run counts as exploded (a push reaches ~1 L/s)
    double blowupSpin = 1e3;      ///< angular speed (rad/s) beyond which the run counts as exploded
    /// A fixed part's surface pieces (one per triangle) simulate as one static triangle mesh whose shared edges
    /// do not push back (Bullet's internal-edge utility), not as flat hulls that snag at every seam.
    bool surfaceMeshes = true;
    double edgeFraction = 2.0;  ///< ... where a contact within this x the penetration tolerance of an edge is on the edge
    bool polyhedralContacts = true;  ///< full face-face contact manifolds (Bullet's hull clipping), not 1 GJK point
    double ccdFraction = 0.5;     ///< CCD: a step moving the part more than this x its thinnest piece is swept (every
                                  ///< piece, own sweep: Bullet's CCD skips compound bodies) and cut at the impact
    double recordFraction = 1.0;  ///< frames record a pose every this x the problem's motion step of displacement
    /// A step whose reach (farthest point's displacement) x this, plus the pieces' margins, is below the clearance
    /// given by setClearance skips Bullet's narrowphase for the moving part (and drops its stale contact points):
    /// no contact can act in it. 0 = never skip.
    double clearSkipFactor = 2.0;
};

enum class SimStatus { Ok, NonFinite, Exploded };
const char* toString(SimStatus status);

/// What one frame (frameSkip steps under a constant force) did.
struct FrameResult {
    SimStatus status = SimStatus::Ok;
    /// Poses recorded along the frame, excluding the start pose: one every recordFraction x motion step of
    /// displacement, and the final one. Every recorded pose is valid and every segment between consecutive
    /// ones (from the start pose on) passes the problem's motion validator; the frame stops before the first
    /// that does not (`invalid`), or when the part leaves the state bounds (`leftBounds`).
    std::vector<Pose> poses;
    bool leftBounds = false;
    bool invalid = false;
    int steps = 0;
};

class SimWorld {
public:
    /// The problem must outlive the world.
    explicit SimWorld(const ExtractionProblem& problem, const SimOptions& options = {});
    ~SimWorld();
    SimWorld(const SimWorld&) = delete;
    SimWorld& operator=(const SimWorld&) = delete;

    /// Places the moving part at `pose`, at rest (teleport: only for initial conditions, never to move it).
    void reset(const Pose& pose);
    void reset(const ompl::base::State* state) { reset(problem_.poseOf(state)); }
    /// Sets the velocity (scene units / s, rad / s) of the moving part.
    void setVelocity(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular = Eigen::Vector3d::Zero());
    void stopMotion() { setVelocity(Eigen::Vector3d::Zero()); }

    /// One step of dt under `force` (and `torque` in SE(3); ignored in R^3, where rotation is locked).
    SimStatus step(const Eigen::Vector3d& force, const Eigen::Vector3d& torque = Eigen::Vector3d::Zero());
    /// The moving part's smallest distance to the fixed parts at its current pose, measured on the exact pieces
    /// (CollisionChecker::signedDistance; a lower bound is fine), for the next step only (see clearSkipFactor).
    void setClearance(double clearance) { clearance_ = clearance; }
    /// Steps whose narrowphase was skipped because setClearance proved them clear.
    std::uint64_t skippedSteps() const { return skipped_; }
    /// frameSkip steps from rest under a constant force, recording and validating poses (see FrameResult).
    FrameResult frame(const Eigen::Vector3d& force, const Eigen::Vector3d& torque = Eigen::Vector3d::Zero());

    Pose pose() const;
    void readState(ompl::base::State* state) const { problem_.setState(state, pose()); }
    Eigen::Vector3d linearVelocity() const;   ///< scene units / s
    Eigen::Vector3d angularVelocity() const;  ///< rad / s
    /// Sum of the normal impulses of every contact on the moving part in the last step, in (unit mass) x L / s.
    double lastContactImpulse() const { return lastImpulse_; }
    /// Deepest contact penetration Bullet reported in the last step (scene units, >= 0).
    double lastContactDepth() const { return lastDepth_; }
    std::size_t contactCount() const { return lastContacts_; }

    double mass() const { return 1.0; }
    /// Force of a default push: moves the part pushFraction L in one frame from rest in free space.
    double pushForce() const;
    /// Torque of a default twist: turns the part pushAngle in one frame from rest about its axis of largest inertia.
    double pushTorque() const;
    /// Inertia tensor (scene units) of the moving part about its rotation centre, in the world frame.
    Eigen::Matrix3d inertiaWorld() const;

    const SimOptions& options() const { return options_; }
    const ExtractionProblem& problem() const { return problem_; }
    double frameTime() const { return options_.dt * options_.frameSkip; }
    /// Radius of the moving part about its rotation centre (scene units).
    double movingRadius() const { return radius_; }
    std::uint64_t stepCount() const { return steps_; }

    struct Impl;

private:
    const ExtractionProblem& problem_;
    SimOptions options_;
    std::unique_ptr<Impl> impl_;
    double radius_ = 0.0;
    double lastImpulse_ = 0.0, lastDepth_ = 0.0;
    std::size_t lastContacts_ = 0;
    std::uint64_t steps_ = 0;
    double clearance_ = -1.0;  // scene units; < 0: unknown
    std::uint64_t skipped_ = 0;
};

}  // namespace unbolt::sim
