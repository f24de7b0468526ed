#pragma once
// OMPL problem setup for an extraction: state space, validity, motion validation, start and goal.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/CollisionChecker.h"
#include "core/Scene.h"

namespace unbolt {

/// What the start (assembled) state looks like before planning.
enum class StartStatus { Valid, Penetrating, AlreadySeparated };
const char* toString(StartStatus status);

struct ProblemOptions {
    bool rotation = false;  ///< SE(3) instead of translation-only R^3
    /// Absolute penetration tolerance (scene units, > 0). Unset: the scene's, else its derived one
    /// (ToleranceRule.h, assembly folders), else toleranceFraction x L.
    std::optional<double> penetrationTolerance;
    /// Assemble-Them-All's adaptive rule: tolerance = start depth + 1e-3 L, so a CAD start that
    /// slightly overlaps can proceed (knowingly: the depth is reported).
    bool adaptiveTolerance = false;
    /// Default tolerance as a fraction of L (Assemble-Them-All's 1e-2 on L = 10 scenes).
    double toleranceFraction = 1e-3;
    /// Floor of the motion step as a fraction of L: decompositions can yield near-flat pieces whose
    /// thickness says nothing about the real wall (the step is max(half the thinnest piece, floor)).
    double minStepFraction = 1e-4;
    /// Tolerance of the scene's goal pose (Scene::goal), overriding the scene's; unset: the scene's.
    std::optional<double> goalTolerance;
};

class SceneMotionValidator;

/// Everything a planner needs, built from a scene.
struct ExtractionProblem {
    std::shared_ptr<const Scene> scene;
    std::shared_ptr<CollisionChecker> checker;
    ompl::base::SpaceInformationPtr si;
    ompl::base::ProblemDefinitionPtr pdef;
    bool rotation = false;
    double scale = 1.0;           ///< L
    double tolerance = 0.0;       ///< penetration tolerance used
    std::string toleranceSource;  ///< the rule tolerance comes from, as the summary (describe) says it
    double motionStep = 0.0;      ///< longest unchecked step (moving-point displacement), <= half thinnest piece
    std::string motionStepSource;  ///< where motionStep comes from, as the summary (describe) says it
    StartStatus startStatus = StartStatus::Valid;
    double startDepth = 0.0;      ///< penetration depth at the start
    Pose start;                   ///< the start pose (Scene::start, else the assembled pose)
    std::optional<GoalPose> goalPose;  ///< the goal pose and its tolerance; unset: the "disassembled" goal

    std::shared_ptr<SceneMotionValidator> validator;  ///< si's motion validator

    /// Sets the stop condition polled inside every motion check (see SceneMotionValidator::setStop).
    void setStop(std::function<bool()> stop) const;
    /// Pose of an OMPL state of si's space.
    Pose poseOf(const ompl::base::State* state) const;
    /// Writes a pose into an OMPL state.
    void setState(ompl::base::State* state, const Pose& pose) const;
};

/// Translation bounds of Assemble-Them-All: the moving part can reach half its size beyond any fixed part,
/// lower = (min_fixed - max_moving) - 0.5 size_moving, upper = (max_fixed - min_moving) + 0.5 size_moving.
Aabb assemblyTranslationBounds(const Scene& scene);

/// The translation bounds of a problem on `scene`: Scene::translationBounds, else assemblyTranslationBounds widened
/// to hold the start and the goal pose with the same margin (half the moving part's size).
Aabb translationBox(const Scene& scene);

/// Pose of a state of the R^3 (rotation = false) or SE(3) (rotation = true) space.
Pose poseFromState(const ompl::base::State* state, bool rotation);

/// Builds the OMPL problem: start Scene::start (else the assembled pose), goal Scene::goal as a PoseGoal (else
/// the "disassembled" goal), translation bounds Scene::translationBounds (else Assemble-Them-All's,
/// widened to hold the start and the goal pose with the same margin, half the moving part's size). Never throws
/// for planning outcomes: a penetrating or already separated (for a goal pose: already there)
/// start is reported in startStatus (the start state is added either way; callers check startStatus
/// before planning, as `unbolt plan` does).
/// Throws InputError for bad options (non-positive tolerance, a goal tolerance below 0, a goal or start pose
/// that turns the part in an R^3 problem or lies outside the bounds).
ExtractionProblem makeProblem(std::shared_ptr<const Scene> scene, const ProblemOptions& options = {});

/// Human-readable multi-line summary: parts, pieces, bounds, L, tolerance, start status.
std::string describe(const ExtractionProblem& problem);

}  // namespace unbolt
