#include "core/Problem.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <spdlog/spdlog.h>

#include <cmath>
#include <sstream>

#include "core/DisassembledGoal.h"
#include "core/Errors.h"
#include "core/MotionValidator.h"
#include "core/PoseGoal.h"

namespace unbolt {

namespace ob = ompl::base;

const char* toString(StartStatus status) {
    switch (status) {
        case StartStatus::Valid:
            return "valid";
        case StartStatus::Penetrating:
            return "penetrating";
        case StartStatus::AlreadySeparated:
            return "already-separated";
    }
    return "unknown";
}

Aabb assemblyTranslationBounds(const Scene& scene) {
    const Aabb fixed = scene.fixedBounds();
    const Aabb moving = scene.moving().bounds();
    const Eigen::Vector3d size = moving.size();
    Aabb box;
    box.min = (fixed.min - moving.max) - 0.5 * size;
    box.max = (fixed.max - moving.min) + 0.5 * size;
    return box;
}

Aabb translationBox(const Scene& scene) {
    if (scene.translationBounds) return *scene.translationBounds;
    // Assemble-Them-All's box, widened to hold a start or goal pose beyond it (with the same margin).
    Aabb box = assemblyTranslationBounds(scene);
    const Eigen::Vector3d margin = 0.5 * scene.moving().bounds().size();
    for (const auto& pose : {scene.start, scene.goal ? std::optional<Pose>(scene.goal->pose) : std::nullopt})
        if (pose) {
            box.add(pose->translation - margin);
            box.add(pose->translation + margin);
        }
    return box;
}

Pose poseFromState(const ob::State* state, bool rotation) {
    Pose pose;
    if (rotation) {
        const auto* s = state->as<ob::SE3StateSpace::StateType>();
        pose.translation = {s->getX(), s->getY(), s->getZ()};
        const auto& q = s->rotation();
        pose.rotation = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
    } else {
        const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
        pose.translation = {s->values[0], s->values[1], s->values[2]};
    }
    return pose;
}

void ExtractionProblem::setStop(std::function<bool()> stop) const {
    if (validator) validator->setStop(std::move(stop));
}

Pose ExtractionProblem::poseOf(const ob::State* state) const { return poseFromState(state, rotation); }

void ExtractionProblem::setState(ob::State* state, const Pose& pose) const {
    if (rotation) {
        auto* s = state->as<ob::SE3StateSpace::StateType>();
        s->setXYZ(pose.translation.x(), pose.translation.y(), pose.translation.z());
        auto& q = s->rotation();
        q.x = pose.rotation.x();
        q.y = pose.rotation.y();
        q.z = pose.rotation.z();
        q.w = pose.rotation.w();
    } else {
        auto* s = state->as<ob::RealVectorStateSpace::StateType>();
        for (int i = 0; i < 3; ++i) s->values[i] = pose.translation[i];
    }
}

namespace {

/// State validity: inside the bounds and no piece pair penetrating beyond the tolerance.
class SceneValidityChecker : public ob::StateValidityChecker {
public:
    SceneValidityChecker(const ob::SpaceInformationPtr& si, std::shared_ptr<CollisionChecker> checker, bool rotation)
        : ob::StateValidityChecker(si), checker_(std::move(checker)), rotation_(rotation) {}

    bool isValid(const ob::State* state) const override {
        return si_->satisfiesBounds(state) && checker_->isValid(poseFromState(state, rotation_));
    }

private:
    std::shared_ptr<CollisionChecker> checker_;
    bool rotation_;
};

ob::RealVectorBounds translationBounds(const Scene& scene) {
    const Aabb box = translationBox(scene);
    ob::RealVectorBounds bounds(3);
    for (int i = 0; i < 3; ++i) {
        bounds.setLow(i, box.min[i]);
        bounds.setHigh(i, box.max[i]);
    }
    return bounds;
}

/// A start or goal pose must be a state of the space: no rotation in R^3, inside the bounds.
void checkPose(const ExtractionProblem& problem, const ob::State* state, const Pose& pose, const std::string& what) {
    if (!problem.rotation && pose.rotation.angularDistance(Eigen::Quaterniond::Identity()) > 1e-12)
        throw InputError(what, "turns the part, and the problem is translation-only (R^3)",
                         "plan in SE(3) (--rotation, or \"rotation\": true), or give the pose without a rotation");
    if (!problem.si->satisfiesBounds(state))
        throw InputError(what, "lies outside the translation bounds of the problem",
                         "move the pose inside the volume (or the assembly's bounds)");
}

}  // namespace

ExtractionProblem makeProblem(std::shared_ptr<const Scene> scene, const ProblemOptions& options) {
    if (!scene) throw InputError("problem", "no scene given");
    scene->validate();
    ExtractionProblem problem;
    problem.scene = scene;
    problem.rotation = options.rotation;
    problem.scale = scene->scale();
    if (!(options.toleranceFraction > 0))
        throw InputError("tolerance fraction", "must be > 0, got " + std::to_string(options.toleranceFraction));

    double tolerance = options.toleranceFraction * problem.scale;
    std::ostringstream fraction;
    fraction << options.toleranceFraction << " L";
    problem.toleranceSource = fraction.str();
    if (scene->derivedTolerance) {
        tolerance = *scene->derivedTolerance;
        problem.toleranceSource = "derived: " + scene->toleranceRule;
    }
    if (scene->penetrationTolerance) {
        tolerance = *scene->penetrationTolerance;
        problem.toleranceSource = "the scene's";
    }
    if (options.penetrationTolerance) {
        if (!(*options.penetrationTolerance > 0) || !std::isfinite(*options.penetrationTolerance))
            throw InputError("--penetration-tolerance",
                             "must be a positive number, got " + std::to_string(*options.penetrationTolerance),
                             "pass a value > 0 in scene units, or --adaptive-tolerance");
        tolerance = *options.penetrationTolerance;
        problem.toleranceSource = "--penetration-tolerance";
    }
    // Measure the start depth first (penetrationDepth does not depend on the tolerance), then apply the rule;
    // the collision structures are built once and shared.
    const CollisionChecker structures(scene, tolerance > 0 && std::isfinite(tolerance) ? tolerance : problem.scale);
    problem.start = scene->start.value_or(Pose{});
    problem.startDepth = structures.penetrationDepth(problem.start);
    if (options.adaptiveTolerance) {
        tolerance = problem.startDepth + options.toleranceFraction * problem.scale;
        std::ostringstream rule;
        rule << "adaptive: start depth " << problem.startDepth << " + " << fraction.str();
        problem.toleranceSource = rule.str();
    }
    problem.tolerance = tolerance;
    problem.checker = std::make_shared<CollisionChecker>(structures, tolerance);

    ob::StateSpacePtr space;
    if (problem.rotation) {
        auto se3 = std::make_shared<ob::SE3StateSpace>();
        se3->setBounds(translationBounds(*scene));
        space = se3;
    } else {
        auto rv = std::make_shared<ob::RealVectorStateSpace>(3);
        rv->setBounds(translationBounds(*scene));
        space = rv;
    }
    problem.si = std::make_shared<ob::SpaceInformation>(space);
    problem.si->setStateValidityChecker(
        std::make_shared<SceneValidityChecker>(problem.si, problem.checker, problem.rotation));
    // Longest unchecked step: half the thinnest solid convex piece, so no wall fits between two checks. Flat
    // surface pieces do not limit it: conservative advancement is exact on them (the gap of two convex sets
    // is convex along a translation), so kSurfaceStepFraction of L bounds only the search radius.
    constexpr double kSurfaceStepFraction = 1e-2;
    const double thinnest = scene->thinnestPiece();
    problem.motionStep = std::isfinite(thinnest) ? 0.5 * thinnest : kSurfaceStepFraction * problem.scale;
    problem.motionStepSource = std::isfinite(thinnest) ? "half the thinnest solid piece" : "1e-2 L: no solid piece";
    const double floorStep = options.minStepFraction * problem.scale;
    if (!(problem.motionStep >= floorStep)) {
        spdlog::warn("thinnest convex piece is {:.3g}; motion step floored at {:.3g} ({} L)", 2 * problem.motionStep,
                     floorStep, options.minStepFraction);
        problem.motionStep = floorStep;
        problem.motionStepSource = std::isfinite(thinnest) ? "floored: the thinnest solid piece is thinner"
                                                           : "floored: no solid piece, and 1e-2 L is below the floor";
    }
    problem.validator = std::make_shared<SceneMotionValidator>(problem.si, problem.checker, problem.rotation,
                                                               problem.motionStep, scene->movingRadius());
    problem.si->setMotionValidator(problem.validator);
    problem.si->setStateValidityCheckingResolution(
        std::min(0.5, problem.motionStep / std::max(1e-300, space->getMaximumExtent())));
    problem.si->setup();

    problem.pdef = std::make_shared<ob::ProblemDefinition>(problem.si);
    ob::ScopedState<> start(space);
    problem.setState(start.get(), problem.start);
    if (scene->start) checkPose(problem, start.get(), problem.start, "the start pose");  // the assembled one is a given
    problem.pdef->addStartState(start);
    bool arrived = false;
    if (scene->goal) {
        GoalPose goalPose = *scene->goal;
        if (options.goalTolerance) goalPose.tolerance = *options.goalTolerance;
        if (!(goalPose.tolerance >= 0) || !std::isfinite(goalPose.tolerance))
            throw InputError("--goal-tolerance", "must be a number >= 0, got " + std::to_string(goalPose.tolerance),
                             "pass a distance in the state space's metric (default: OMPL's, machine epsilon)");
        ob::ScopedState<> goalState(space);
        problem.setState(goalState.get(), goalPose.pose);
        checkPose(problem, goalState.get(), goalPose.pose, "the goal pose");
        auto goal = std::make_shared<PoseGoal>(problem.si, goalState.get(), goalPose);
        arrived = goal->isSatisfied(start.get());
        problem.pdef->setGoal(goal);
        problem.goalPose = goalPose;
    } else {
        const bool rotation = problem.rotation;
        auto goal = std::make_shared<DisassembledGoal>(
            problem.si, scene, [rotation](const ob::State* st) { return poseFromState(st, rotation); });
        arrived = goal->isDisassembled(problem.start);
        problem.pdef->setGoal(goal);
    }

    if (problem.startDepth > tolerance)
        problem.startStatus = StartStatus::Penetrating;
    else if (arrived)
        problem.startStatus = StartStatus::AlreadySeparated;
    else
        problem.startStatus = StartStatus::Valid;
    return problem;
}

namespace {
/// A part's collision model in words: its convex solids and its flat surface pieces (triangles) apart.
std::string collisionPieces(const Part& part) {
    std::size_t surface = 0;
    for (const auto& piece : part.pieces) surface += piece.flat() ? 1 : 0;
    const std::size_t solid = part.pieces.size() - surface;
    std::ostringstream out;
    if (solid > 0 || surface == 0)
        out << solid << (solid == 1 ? " convex piece" : " convex pieces") << (part.decomposed ? " (some from HACD)" : "");
    if (solid > 0 && surface > 0) out << " + ";
    if (surface > 0) out << surface << (surface == 1 ? " surface triangle" : " surface triangles") << " as pieces";
    return out.str();
}
}  // namespace

std::string describe(const ExtractionProblem& problem) {
    const Scene& scene = *problem.scene;
    std::ostringstream out;
    out.precision(6);
    out << "scene        " << (scene.name.empty() ? "(unnamed)" : scene.name) << "  [" << scene.units << "]\n";
    for (std::size_t i = 0; i < scene.parts.size(); ++i) {
        const Part& p = scene.parts[i];
        const Eigen::Vector3d s = p.bounds().size();
        out << (i == 0 ? "moving       " : "fixed        ") << p.name << ": " << p.mesh.triangles.size()
            << " triangles, " << collisionPieces(p) << ", size " << s.x() << " x " << s.y() << " x " << s.z() << "\n";
    }
    out << "scale L      " << problem.scale << "\n";
    out << "state space  " << (problem.rotation ? "SE(3)" : "R^3 (translation)") << "\n";
    out << "tolerance    " << problem.tolerance << " " << scene.units << " (penetration depth allowed; "
        << problem.toleranceSource << ")\n";
    out << "motion step  " << problem.motionStep << " " << scene.units
        << " (" << problem.motionStepSource << "; the longest unchecked move of a point of the part)\n";
    for (std::size_t i = 0; i < scene.parts.size(); ++i) {
        const Part& p = scene.parts[i];
        const PartReport& r = p.report;
        if (r.exactPieces + r.hacdPieces + r.surfacePieces == 0) continue;  // built-in: exact by construction
        out << "repair       " << p.name << ": " << r.repair.summary() << "\n";
        out << "pieces       " << p.name << ": " << r.exactPieces << " exact, " << r.hacdPieces
            << " from verified HACD, " << r.surfacePieces << " surface (one per triangle)\n";
        for (const auto& note : r.notes) out << "note         " << p.name << ": " << note << "\n";
    }
    out << "start        " << toString(problem.startStatus) << ", depth " << problem.startDepth << "\n";
    if (problem.goalPose) {
        const Pose& g = problem.goalPose->pose;
        out << "goal         pose (" << g.translation.x() << ", " << g.translation.y() << ", " << g.translation.z()
            << "), turned " << g.rotation.angularDistance(Eigen::Quaterniond::Identity()) << " rad, tolerance "
            << problem.goalPose->tolerance << "\n";
    } else {
        out << "goal         disassembled\n";
    }
    return out.str();
}

}  // namespace unbolt
