#include "baselines/BkRrt.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include <Eigen/Geometry>
#include <limits>

#include "core/Errors.h"

namespace unbolt::baselines {

namespace ob = ompl::base;

struct BkRrt::Node {
    ob::State* state = nullptr;
    Node* parent = nullptr;
    std::vector<Pose> segment;  ///< simulated poses from the parent (exclusive) to this node (inclusive)
};

BkRrt::BkRrt(const ob::SpaceInformationPtr& si, const ExtractionProblem& problem)
    : PhysicsPlanner(si, "bk-rrt", problem) {
    specs_.approximateSolutions = true;
    specs_.directed = true;
    Planner::declareParam<double>("goal_bias", this, &BkRrt::setGoalBias, &BkRrt::getGoalBias, "0.:.05:1.");
    Planner::declareParam<bool>("toward_sample", this, &BkRrt::setTowardSample, &BkRrt::getTowardSample, "0,1");
    Planner::declareParam<double>("min_progress", this, &BkRrt::setMinProgress, &BkRrt::getMinProgress);
}

BkRrt::~BkRrt() { freeMemory(); }


void BkRrt::setup() {
    Planner::setup();
    if (!nn_) nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Node*>(this));
    nn_->setDistanceFunction([this](const Node* a, const Node* b) { return si_->distance(a->state, b->state); });
    if (!world_) world_ = std::make_unique<sim::SimWorld>(problem_, simOptions_);
}

void BkRrt::freeMemory() {
    for (Node* n : nodes_) {
        if (n->state) si_->freeState(n->state);
        delete n;
    }
    nodes_.clear();
    if (nn_) nn_->clear();
}

void BkRrt::clear() {
    Planner::clear();
    sampler_.reset();
    freeMemory();
    iterations_ = 0;
    simStatus_ = "ok";
    if (world_) stepsBefore_ = world_->stepCount();
}

ob::PlannerStatus BkRrt::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    if (!world_) setup();
    ob::Goal* goal = pdef_->getGoal().get();
    auto* goalSampler = dynamic_cast<ob::GoalSampleableRegion*>(goal);
    while (const ob::State* st = pis_.nextStart()) {
        auto* n = new Node;
        n->state = si_->cloneState(st);
        n->segment.push_back(problem_.poseOf(st));
        nodes_.push_back(n);
        nn_->add(n);
    }
    if (nn_->size() == 0) {
        OMPL_ERROR("%s: There are no valid initial states!", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (!sampler_) sampler_ = si_->allocStateSampler();
    simStatus_ = "ok";

    Node* solution = nullptr;
    Node* approx = nullptr;
    double approxDist = std::numeric_limits<double>::infinity();
    for (Node* n : nodes_) {
        double d = 0;
        const bool sat = goal->isSatisfied(n->state, &d);
        if (sat) solution = n;
        if (d < approxDist) approxDist = d, approx = n;
    }
    Node query;
    query.state = si_->allocState();
    const double pushForce = world_->pushForce(), pushTorque = world_->pushTorque();
    const double minProgress = minProgress_ * problem_.scale;
    while (!solution && !ptc) {
        ++iterations_;
        if (goalSampler && rng_.uniform01() < goalBias_ && goalSampler->canSample())
            goalSampler->sampleGoal(query.state);
        else
            sampler_->sampleUniform(query.state);
        Node* near = nn_->nearest(&query);
        const Pose from = problem_.poseOf(near->state), to = problem_.poseOf(query.state);
        Eigen::Vector3d dir = to.translation - from.translation;
        if (!towardSample_ || dir.norm() < 1e-300) {
            dir = Eigen::Vector3d(rng_.gaussian01(), rng_.gaussian01(), rng_.gaussian01());
        }
        if (dir.norm() < 1e-300) continue;
        const Eigen::Vector3d force = pushForce * dir.normalized();
        Eigen::Vector3d torque = Eigen::Vector3d::Zero();
        if (problem_.rotation) {
            Eigen::Vector3d axis;
            if (towardSample_) {
                Eigen::Quaterniond d = to.rotation * from.rotation.conjugate();
                if (d.w() < 0) d.coeffs() = -d.coeffs();
                const Eigen::AngleAxisd aa(d.normalized());
                axis = aa.axis() * std::min(1.0, aa.angle());  // full torque for turns beyond 1 rad
            } else {
                axis = Eigen::Vector3d(rng_.gaussian01(), rng_.gaussian01(), rng_.gaussian01()).normalized();
            }
            torque = pushTorque * axis;
        }
        world_->reset(from);
        const sim::FrameResult frame = world_->frame(force, torque);
        if (frame.status != sim::SimStatus::Ok) {
            simStatus_ = sim::toString(frame.status);
            OMPL_ERROR("%s: %s at iteration %zu; the run ends", getName().c_str(), simStatus_.c_str(), iterations_);
            si_->freeState(query.state);
            return ob::PlannerStatus::CRASH;
        }
        if (frame.poses.empty() || (frame.poses.back().translation - from.translation).norm() +
                                           world_->movingRadius() * frame.poses.back().rotation.angularDistance(from.rotation) <
                                       minProgress)
            continue;
        auto* n = new Node;
        n->state = si_->allocState();
        problem_.setState(n->state, frame.poses.back());
        n->parent = near;
        n->segment = frame.poses;
        nodes_.push_back(n);
        nn_->add(n);
        double d = 0;
        if (goal->isSatisfied(n->state, &d)) solution = n;
        if (d < approxDist) approxDist = d, approx = n;
    }
    si_->freeState(query.state);

    Node* end = solution ? solution : approx;
    if (!end) return ob::PlannerStatus::TIMEOUT;
    if (!solution && !end->parent) return ob::PlannerStatus::TIMEOUT;
    addSegmentPath(end, solution != nullptr, approxDist);
    return solution ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

void BkRrt::getPlannerData(ob::PlannerData& data) const { treeData(nodes_, data); }

}  // namespace unbolt::baselines
