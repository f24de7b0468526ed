#pragma once
#include <functional>
// Physical replay: drive the moving part along a planned path in the Bullet world with a stiff tracking force
// (never teleporting it), and report whether it followed, how deep it went into the walls, the contact impulses
// and whether it ended physically separated.
#include <string>
#include <vector>

#include "sim/SimWorld.h"

namespace unbolt::sim {

struct ReplayOptions {
    double stepFraction = 5e-4;   ///< reference advance per simulation step, fraction of L (0.5 L/s at dt 1e-3)
    /// ... and at most this many penetration tolerances (a fast part is pushed off where it crosses the seams of
    /// adjacent pieces near a wall: at 2.5 tolerances a step a 0.05 mm bayonet's lug strayed 0.067 mm; 0 = no cap)
    double maxStepTolerances = 1.0;
    double trackingGain = 0.5;    ///< fraction of the tracking error the servo removes per step (1 = deadbeat)
    double maxForceFactor = 1e3;  ///< tracking force limit, in default push forces (SimWorld::pushForce)
    double followFactor = 5.0;    ///< followed = tracking error <= this x the penetration tolerance, throughout
    int settleSteps = 100;        ///< steps holding the final pose before the separation test
    std::size_t maxSteps = 2000000;  ///< cap on steps: longer paths are replayed faster (a larger stepFraction)
    int depthEvery = 1;           ///< measure the penetration depth (core's checker) every this many steps
    bool keepTrajectory = false;  ///< keep the simulated poses (one every recordEvery steps)
    int recordEvery = 10;
    /// Called every 256 steps with (steps done, steps in all), e.g. for a progress line; may be empty.
    std::function<void(std::size_t, std::size_t)> progress;
};

struct ReplayResult {
    std::string status = "ok";      ///< "ok", "empty-path", or the SimStatus that ended the run (blew up)
    std::string geometry;           ///< what was simulated: the parts' convex pieces and how they came about
    bool followed = false;          ///< tracking error stayed within followTolerance the whole way
    bool separated = false;         ///< the final simulated pose satisfies the disassembled goal
    bool physical = false;          ///< followed, separated, maxPenetration <= the penetration tolerance, status ok
    double followTolerance = 0.0;   ///< scene units
    double maxTrackingError = 0.0;  ///< scene units: translation error + radius x rotation error
    double finalTrackingError = 0.0;
    /// Orientation part of the tracking error (radians, angle between the simulated and the reference
    /// rotation; the servo tracks it with a torque in SE(3)): largest along the way and at the end.
    double maxOrientationError = 0.0;
    double finalOrientationError = 0.0;
    double referenceTurn = 0.0;  ///< how far the reference path turns the part: sum of its segments' angles (radians)
    long firstDeviationSegment = -1;  ///< path segment where the error first exceeded followTolerance, -1 if never
    double maxPenetration = 0.0;      ///< deepest penetration (core's CollisionChecker) of any simulated pose
    double maxBulletDepth = 0.0;      ///< deepest contact Bullet reported (scene units)
    double maxContactImpulse = 0.0;   ///< largest per-step sum of contact normal impulses, unit mass x L / s
    double totalContactImpulse = 0.0; ///< sum over the run, unit mass x L / s
    std::size_t contactSteps = 0;     ///< steps with at least one touching contact
    std::size_t clearSteps = 0;       ///< steps proven clear by the exact pieces: Bullet's narrowphase skipped
    std::size_t steps = 0;
    double simulatedTime = 0.0;       ///< s
    double wallTime = 0.0;            ///< s
    Pose finalPose;
    std::vector<Pose> trajectory;     ///< with keepTrajectory
};

/// Replays `path` (poses of the moving part, relative to assembled, scene units) in a fresh world. The part starts
/// at rest at path.front(). Never throws for physical outcomes; InputError for a path with non-finite entries.
ReplayResult replayPath(const ExtractionProblem& problem, const std::vector<Pose>& path,
                        const ReplayOptions& options = {}, const SimOptions& simOptions = {});

}  // namespace unbolt::sim
