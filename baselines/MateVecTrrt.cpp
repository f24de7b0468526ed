#include "baselines/MateVecTrrt.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>

#include "core/ConvexPiece.h"
#include "core/Problem.h"

namespace unbolt::baselines {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::vector<Eigen::Vector3d> matingVectors(const Scene& scene, double mergeCosine) {
    std::vector<Eigen::Vector3d> normals;
    for (const Part& part : scene.parts) {
        const Mesh& mesh = part.mesh;
        for (const auto& t : mesh.triangles) {
            const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
            const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
            const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
            const Eigen::Vector3d n = (b - a).cross(c - a);
            const double len = n.norm();
            if (len > 0.0 && std::isfinite(len)) normals.push_back(n / len);
        }
    }
    // numpy.unique(axis=0): lexicographic order, exact duplicates removed.
    auto less = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
        return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
    };
    std::sort(normals.begin(), normals.end(), less);
    normals.erase(std::unique(normals.begin(), normals.end()), normals.end());

    std::vector<Eigen::Vector3d> kept;
    for (const auto& n : normals) {
        bool merged = false;
        for (const auto& k : kept)
            if (k.dot(n) > mergeCosine) {
                merged = true;
                break;
            }
        if (!merged) kept.push_back(n);
    }
    return kept;
}

MateVecTrrt::MateVecTrrt(const ob::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene)
    : ob::Planner(si, "MateVecTRRT"), scene_(std::move(scene)) {
    if (!scene_) throw ompl::Exception("MateVecTRRT needs a scene");
    specs_.approximateSolutions = false;
    specs_.directed = true;

    declareParam<double>("mating_cosine", this, &MateVecTrrt::setMatingCosine, &MateVecTrrt::getMatingCosine,
                         "0.:0.01:1.");
    declareParam<double>("probe_length", this, &MateVecTrrt::setProbeLength, &MateVecTrrt::getProbeLength,
                         "0.:0.1:100.");
    declareParam<double>("step", this, &MateVecTrrt::setStep, &MateVecTrrt::getStep);
    declareParam<double>("goal_bias", this, &MateVecTrrt::setGoalBias, &MateVecTrrt::getGoalBias, "0.:.05:1.");
    declareParam<double>("bbox_margin", this, &MateVecTrrt::setBboxMargin, &MateVecTrrt::getBboxMargin);
    declareParam<bool>("rotation_probes", this, &MateVecTrrt::setRotationProbes, &MateVecTrrt::getRotationProbes,
                       "0,1");
    declareParam<double>("rotation_step", this, &MateVecTrrt::setRotationStep, &MateVecTrrt::getRotationStep);
    declareParam<double>("probe_angle", this, &MateVecTrrt::setProbeAngle, &MateVecTrrt::getProbeAngle);

    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
    addPlannerProgressProperty("probe steps INTEGER", [this] { return std::to_string(probeSteps_); });
    addPlannerProgressProperty("rotation probe steps INTEGER", [this] { return std::to_string(rotationProbeSteps_); });
}

MateVecTrrt::~MateVecTrrt() { freeMemory(); }

void MateVecTrrt::freeMemory() {
    for (Motion* m : motions_) {
        if (m->state != nullptr) si_->freeState(m->state);
        delete m;
    }
    motions_.clear();
    goalMotion_ = nullptr;
    exits_.fill(Exit{});
}

void MateVecTrrt::clear() {
    Planner::clear();
    sampler_.reset();
    freeMemory();
    if (nn_) nn_->clear();
    probesDone_ = false;
    solvedByProbe_ = false;
    probeSteps_ = 0;
    rotationProbeSteps_ = 0;
    iterations_ = 0;
}

void MateVecTrrt::setup() {
    Planner::setup();
    const ob::StateSpace* space = si_->getStateSpace().get();
    if (dynamic_cast<const ob::SE3StateSpace*>(space) != nullptr)
        rotation_ = true;
    else if (const auto* rv = dynamic_cast<const ob::RealVectorStateSpace*>(space); rv && rv->getDimension() == 3)
        rotation_ = false;
    else
        throw ompl::Exception(getName() + ": needs the R^3 or SE(3) space of an extraction problem, got '" +
                              space->getName() + "'");
    if (!(step_ > 0.0)) throw ompl::Exception(getName() + ": step must be > 0");
    if (!(goalBias_ >= 0.0 && goalBias_ <= 1.0)) throw ompl::Exception(getName() + ": goal_bias must be in [0, 1]");
    if (!(rotationStep_ > 0.0)) throw ompl::Exception(getName() + ": rotation_step must be > 0");

    scale_ = scene_->scale();
    fixedBox_ = scene_->fixedBounds();
    movingBox0_ = scene_->moving().bounds();
    center_ = scene_->rotationCenter();
    std::vector<Eigen::Vector3d> pts = scene_->moving().mesh.vertices;
    for (const auto& piece : scene_->moving().pieces) pts.insert(pts.end(), piece.points.begin(), piece.points.end());
    movingRadius_ = scene_->movingRadius();
    movingPoints_ = ConvexPiece::fromPoints(std::move(pts)).points;
    matingVectors_ = baselines::matingVectors(*scene_, matingCosine_);
    const ob::RealVectorBounds& b = rotation_ ? space->as<ob::SE3StateSpace>()->getBounds()
                                              : space->as<ob::RealVectorStateSpace>()->getBounds();
    bounds_ = b;

    if (!nn_) nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this));
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); });
}

Eigen::Vector3d MateVecTrrt::translationOf(const ob::State* state) const {
    return poseFromState(state, rotation_).translation;
}

void MateVecTrrt::setTranslation(ob::State* state, const Eigen::Vector3d& t) const {
    if (rotation_) {
        state->as<ob::SE3StateSpace::StateType>()->setXYZ(t.x(), t.y(), t.z());
    } else {
        auto* s = state->as<ob::RealVectorStateSpace::StateType>();
        for (int i = 0; i < 3; ++i) s->values[i] = t[i];
    }
}

Aabb MateVecTrrt::movingBox(const ob::State* state) const {
    const Pose pose = poseFromState(state, rotation_);
    Aabb box;
    if (!rotation_) {
        box.min = movingBox0_.min + pose.translation;
        box.max = movingBox0_.max + pose.translation;
        return box;
    }
    for (const auto& p : movingPoints_) box.add(applyPose(pose, center_, p));
    return box;
}

double MateVecTrrt::displacement(const ob::State* a, const ob::State* b) const {
    const Pose pa = poseFromState(a, rotation_);
    const Pose pb = poseFromState(b, rotation_);
    double d = (pa.translation - pb.translation).norm();
    if (rotation_) d += pa.rotation.angularDistance(pb.rotation) * movingRadius_;
    return d;
}

bool MateVecTrrt::isGoal(const ob::State* state) const { return pdef_->getGoal()->isSatisfied(state); }

MateVecTrrt::Motion* MateVecTrrt::addMotion(const ob::State* state, Motion* parent) {
    auto* m = new Motion;
    m->state = si_->allocState();
    si_->copyState(m->state, state);
    m->parent = parent;
    nn_->add(m);
    motions_.push_back(m);
    // Keep, per exit direction, the node whose bounding box is closest to leaving the fixed box.
    const Aabb box = movingBox(m->state);
    for (int axis = 0; axis < 3; ++axis) {
        const double toMin = std::max(0.0, box.max[axis] - fixedBox_.min[axis]);
        const double toMax = std::max(0.0, fixedBox_.max[axis] - box.min[axis]);
        Exit& lo = exits_[static_cast<std::size_t>(2 * axis)];
        Exit& hi = exits_[static_cast<std::size_t>(2 * axis + 1)];
        if (lo.motion == nullptr || toMin < lo.distance) lo = {m, toMin};
        if (hi.motion == nullptr || toMax < hi.distance) hi = {m, toMax};
    }
    return m;
}

double MateVecTrrt::boundsFraction(const ob::State* from, const ob::State* to) const {
    const Eigen::Vector3d a = translationOf(from), b = translationOf(to);
    double t = 1.0;
    for (int i = 0; i < 3; ++i) {
        const double lo = bounds_.low[static_cast<std::size_t>(i)], hi = bounds_.high[static_cast<std::size_t>(i)];
        if (b[i] > hi && b[i] != a[i]) t = std::min(t, (hi - a[i]) / (b[i] - a[i]));
        if (b[i] < lo && b[i] != a[i]) t = std::min(t, (lo - a[i]) / (b[i] - a[i]));
    }
    return std::max(0.0, t);
}

double MateVecTrrt::freeFraction(const ob::State* from, const ob::State* to) const {
    std::pair<ob::State*, double> lastValid(nullptr, 0.0);
    if (si_->checkMotion(from, to, lastValid)) return 1.0;
    return lastValid.second;
}

MateVecTrrt::Motion* MateVecTrrt::translationProbes(Motion* from, const ob::PlannerTerminationCondition& ptc,
                                                    bool* interrupted) {
    const ob::State* start = from->state;
    const double stepLength = step_ * scale_;
    const double probeLength = probeLength_ * scale_;
    const Eigen::Vector3d t0 = translationOf(start);
    ob::State* end = si_->allocState();
    ob::State* q = si_->allocState();
    Motion* goal = nullptr;
    for (const Eigen::Vector3d& v : matingVectors_) {
        if (ptc()) {
            *interrupted = true;
            break;
        }
        // One validator call finds how far the straight probe stays collision-free (inside the bounds);
        // then the steps up to there are goal-tested in order, as ATA's step-wise loop does.
        si_->copyState(end, start);
        setTranslation(end, t0 + v * probeLength);
        const double reach = probeLength * boundsFraction(start, end) * (1.0 - 1e-12);
        setTranslation(end, t0 + v * reach);
        const double freeLength = reach * freeFraction(start, end);
        for (std::size_t k = 1; static_cast<double>(k) * stepLength <= freeLength; ++k) {
            if (ptc()) {
                *interrupted = true;
                break;
            }
            si_->copyState(q, start);
            setTranslation(q, t0 + v * (static_cast<double>(k) * stepLength));
            ++probeSteps_;
            if (isGoal(q)) {
                goal = addMotion(q, from);  // one straight segment from `from`
                break;
            }
        }
        if (*interrupted || goal != nullptr) break;
    }
    si_->freeState(end);
    si_->freeState(q);
    return goal;
}

bool MateVecTrrt::runProbes(const ob::PlannerTerminationCondition& ptc, Motion* startMotion) {
    bool interrupted = false;
    goalMotion_ = translationProbes(startMotion, ptc, &interrupted);
    // SE(3): turn about each mating vector (through the rotation centre) step by step up to the first
    // collision or probe_angle; every turned state joins the tree and is probed with the straight probes.
    if (rotation_ && rotationProbes_ && goalMotion_ == nullptr && !interrupted) {
        const Pose start = poseFromState(startMotion->state, true);
        ob::State* q = si_->allocState();
        for (const Eigen::Vector3d& axis : matingVectors_) {
            Motion* last = startMotion;
            for (std::size_t k = 1; static_cast<double>(k) * rotationStep_ <= probeAngle_ * (1.0 + 1e-12); ++k) {
                if (ptc()) {
                    interrupted = true;
                    break;
                }
                const Eigen::Quaterniond r =
                    (Eigen::Quaterniond(Eigen::AngleAxisd(static_cast<double>(k) * rotationStep_, axis)) * start.rotation)
                        .normalized();
                si_->copyState(q, startMotion->state);
                auto& rot = q->as<ob::SE3StateSpace::StateType>()->rotation();
                rot.x = r.x(), rot.y = r.y(), rot.z = r.z(), rot.w = r.w();
                ++rotationProbeSteps_;
                if (!si_->checkMotion(last->state, q)) break;
                last = addMotion(q, last);
                if (isGoal(last->state)) {
                    goalMotion_ = last;
                    break;
                }
                goalMotion_ = translationProbes(last, ptc, &interrupted);
                if (interrupted || goalMotion_ != nullptr) break;
            }
            if (interrupted || goalMotion_ != nullptr) break;
        }
        si_->freeState(q);
    }
    if (interrupted) {
        goalMotion_ = nullptr;
        return false;
    }
    probesDone_ = true;
    solvedByProbe_ = goalMotion_ != nullptr;
    return true;
}

void MateVecTrrt::reportSolution() {
    std::vector<const Motion*> chain;
    for (const Motion* m = goalMotion_; m != nullptr; m = m->parent) chain.push_back(m);
    auto path = std::make_shared<og::PathGeometric>(si_);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) path->append((*it)->state);
    pdef_->addSolutionPath(path, false, 0.0, getName());
}

MateVecTrrt::Motion* MateVecTrrt::extend(Motion* from, const ob::State* target,
                                         const ob::PlannerTerminationCondition& ptc, bool* reached) {
    ob::State* goalState = si_->allocState();  // the target, clipped to the state bounds
    const double inBounds = boundsFraction(from->state, target);
    if (inBounds < 1.0)
        si_->getStateSpace()->interpolate(from->state, target, inBounds * (1.0 - 1e-12), goalState);
    else
        si_->copyState(goalState, target);
    // One validator call: how far the straight extension stays collision-free. Then a node at every step
    // up to there (ATA adds every step until the first colliding one), each goal-tested.
    const double free = freeFraction(from->state, goalState);
    const double d = displacement(from->state, goalState);
    const auto n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(d / (step_ * scale_))));
    *reached = free >= 1.0 && inBounds >= 1.0;
    ob::State* q = si_->allocState();
    Motion* last = from;
    Motion* solution = nullptr;
    for (std::size_t k = 1; k <= n && static_cast<double>(k) / static_cast<double>(n) <= free; ++k) {
        if (ptc()) {
            *reached = false;
            break;
        }
        si_->getStateSpace()->interpolate(from->state, goalState, static_cast<double>(k) / static_cast<double>(n), q);
        last = addMotion(q, last);
        if (isGoal(last->state)) {
            solution = last;
            break;
        }
    }
    si_->freeState(q);
    si_->freeState(goalState);
    return solution;
}

ob::PlannerStatus MateVecTrrt::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    while (const ob::State* st = pis_.nextStart()) {
        Motion* m = addMotion(st, nullptr);
        if (goalMotion_ == nullptr && isGoal(m->state)) goalMotion_ = m;
    }
    if (motions_.empty()) {
        OMPL_ERROR("%s: there are no valid initial states!", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (goalMotion_ != nullptr) {  // solved before (or the start is already disassembled)
        reportSolution();
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    if (!sampler_) sampler_ = si_->allocStateSampler();

    // 1. Straight probes along the mating vectors, from the first start.
    if (!probesDone_) {
        if (!runProbes(ptc, motions_.front())) {
            OMPL_INFORM("%s: stopped during the probes", getName().c_str());
            return ob::PlannerStatus::TIMEOUT;
        }
        if (solvedByProbe_) {
            reportSolution();
            OMPL_INFORM("%s: solved by a probe (%zu straight steps, %zu turn steps, %zu mating vectors)",
                        getName().c_str(), probeSteps_, rotationProbeSteps_, matingVectors_.size());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
        OMPL_INFORM("%s: %zu probes failed (%zu steps); growing the targetless RRT", getName().c_str(),
                    matingVectors_.size(), probeSteps_);
    }

    // 2. Targetless RRT.
    auto* rmotion = new Motion;
    rmotion->state = si_->allocState();
    ob::State* target = si_->allocState();
    Motion* solution = nullptr;
    const double margin = bboxMargin_ * scale_;
    while (solution == nullptr && !ptc()) {
        const bool toExit = iterations_ == 0 || rng_.uniform01() < goalBias_;
        ++iterations_;
        Motion* from = nullptr;
        if (toExit) {
            std::size_t best = 0;
            for (std::size_t dIdx = 1; dIdx < exits_.size(); ++dIdx)
                if (exits_[dIdx].distance < exits_[best].distance) best = dIdx;
            from = exits_[best].motion;
            const int axis = static_cast<int>(best / 2);
            const double shift = (best % 2 == 0 ? -1.0 : 1.0) * (exits_[best].distance + margin);
            si_->copyState(target, from->state);
            Eigen::Vector3d t = translationOf(target);
            t[axis] += shift;
            setTranslation(target, t);
        } else {
            bool valid = false;
            while (!valid && !ptc()) {  // a collision-free uniform sample, by rejection
                sampler_->sampleUniform(rmotion->state);
                valid = si_->isValid(rmotion->state);
            }
            if (!valid) break;
            si_->copyState(target, rmotion->state);
            from = nn_->nearest(rmotion);
        }
        bool reached = false;
        solution = extend(from, target, ptc, &reached);
    }
    si_->freeState(target);
    si_->freeState(rmotion->state);
    delete rmotion;

    OMPL_INFORM("%s: created %zu states in %zu iterations", getName().c_str(), motions_.size(), iterations_);
    if (solution == nullptr) return ob::PlannerStatus::TIMEOUT;
    goalMotion_ = solution;
    reportSolution();
    return ob::PlannerStatus::EXACT_SOLUTION;
}

void MateVecTrrt::getPlannerData(ob::PlannerData& data) const {
    Planner::getPlannerData(data);
    if (goalMotion_ != nullptr) data.addGoalVertex(ob::PlannerDataVertex(goalMotion_->state));
    for (const Motion* m : motions_) {
        if (m->parent == nullptr)
            data.addStartVertex(ob::PlannerDataVertex(m->state));
        else
            data.addEdge(ob::PlannerDataVertex(m->parent->state), ob::PlannerDataVertex(m->state));
    }
}

}  // namespace unbolt::baselines
