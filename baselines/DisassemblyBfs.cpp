#include "baselines/DisassemblyBfs.h"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <limits>

namespace unbolt::baselines {

namespace ob = ompl::base;

struct DisassemblyBfs::Node {
    ob::State* state = nullptr;
    Pose pose;
    Node* parent = nullptr;
    std::vector<Pose> segment;  ///< simulated poses from the parent (exclusive) to this node (inclusive)
    double cost = 0.0;          ///< path length from the start (translation + radius x rotation)
};

DisassemblyBfs::DisassemblyBfs(const ob::SpaceInformationPtr& si, const ExtractionProblem& problem)
    : PhysicsPlanner(si, "bfs", problem) {
    specs_.approximateSolutions = true;
    specs_.directed = true;
    Planner::declareParam<double>("similarity", this, &DisassemblyBfs::setSimilarity, &DisassemblyBfs::getSimilarity);
    Planner::declareParam<double>("quat_similarity", this, &DisassemblyBfs::setQuatSimilarity,
                                  &DisassemblyBfs::getQuatSimilarity);
    Planner::declareParam<int>("max_frames", this, &DisassemblyBfs::setMaxFrames, &DisassemblyBfs::getMaxFrames,
                               "1:1:100000");
}

DisassemblyBfs::~DisassemblyBfs() { freeMemory(); }

void DisassemblyBfs::setup() {
    Planner::setup();
    if (!world_) world_ = std::make_unique<sim::SimWorld>(problem_, simOptions_);
}

void DisassemblyBfs::freeMemory() {
    for (Node* n : nodes_) {
        if (n->state) si_->freeState(n->state);
        delete n;
    }
    nodes_.clear();
}

void DisassemblyBfs::clear() {
    Planner::clear();
    freeMemory();
    pushes_ = stages_ = 0;
    exhausted_ = false;
    simStatus_ = "ok";
    if (world_) stepsBefore_ = world_->stepCount();
}

bool DisassemblyBfs::similar(const Pose& a, const Pose& b) const {
    if ((a.translation - b.translation).norm() > similarity_ * problem_.scale) return false;
    if (!problem_.rotation) return true;
    const double qd = std::min((a.rotation.coeffs() - b.rotation.coeffs()).norm(),
                               (a.rotation.coeffs() + b.rotation.coeffs()).norm());
    return qd <= quatSimilarity_;
}

ob::PlannerStatus DisassemblyBfs::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    if (!world_) setup();
    ob::Goal* goal = pdef_->getGoal().get();
    std::vector<Node*> frontier;
    while (const ob::State* st = pis_.nextStart()) {
        auto* n = new Node;
        n->state = si_->cloneState(st);
        n->pose = problem_.poseOf(st);
        n->segment.push_back(n->pose);
        nodes_.push_back(n);
        frontier.push_back(n);
    }
    if (nodes_.empty()) {
        OMPL_ERROR("%s: There are no valid initial states!", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    simStatus_ = "ok";
    exhausted_ = false;

    // Actions: unit force along +-x, +-y, +-z; in SE(3) also unit torque about them.
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> actions;
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {1.0, -1.0}) actions.emplace_back(sign * Eigen::Vector3d::Unit(axis), Eigen::Vector3d::Zero());
    if (problem_.rotation)
        for (int axis = 0; axis < 3; ++axis)
            for (double sign : {1.0, -1.0})
                actions.emplace_back(Eigen::Vector3d::Zero(), sign * Eigen::Vector3d::Unit(axis));
    const double force = world_->pushForce(), torque = world_->pushTorque();
    const double radius = world_->movingRadius();
    auto length = [radius](const Pose& a, const Pose& b) {
        return (a.translation - b.translation).norm() + radius * a.rotation.angularDistance(b.rotation);
    };

    Node* solution = nullptr;
    Node* approx = nullptr;
    double approxDist = std::numeric_limits<double>::infinity();
    for (Node* n : nodes_) {
        double d = 0;
        if (goal->isSatisfied(n->state, &d)) solution = n;
        if (d < approxDist) approxDist = d, approx = n;
    }
    ob::State* tmp = si_->allocState();
    bool crashed = false;
    while (!solution && !crashed && !frontier.empty() && !ptc) {
        ++stages_;
        std::vector<Node*> next;
        for (std::size_t i = 0; i < frontier.size() && !solution && !crashed && !ptc; ++i) {
            Node* from = frontier[i];
            for (std::size_t a = 0; a < actions.size() && !solution && !crashed && !ptc; ++a) {
                ++pushes_;
                world_->reset(from->pose);
                std::vector<Pose> segment;
                std::vector<Pose> frameEnds{from->pose};
                bool inGoal = false;
                double endDist = std::numeric_limits<double>::infinity();
                for (int f = 0; f < maxFrames_ && !ptc; ++f) {
                    const sim::FrameResult fr = world_->frame(force * actions[a].first, torque * actions[a].second);
                    if (fr.status != sim::SimStatus::Ok) {
                        simStatus_ = sim::toString(fr.status);
                        OMPL_ERROR("%s: %s; the run ends", getName().c_str(), simStatus_.c_str());
                        crashed = true;
                        break;
                    }
                    segment.insert(segment.end(), fr.poses.begin(), fr.poses.end());
                    if (fr.poses.empty()) break;
                    const Pose& end = fr.poses.back();
                    problem_.setState(tmp, end);
                    inGoal = goal->isSatisfied(tmp, &endDist);
                    if (inGoal || fr.invalid || fr.leftBounds) break;
                    bool stuck = false;
                    for (const Pose& e : frameEnds)
                        if (similar(end, e)) stuck = true;
                    if (stuck) break;
                    frameEnds.push_back(end);
                }
                if (crashed || segment.empty()) continue;
                const Pose end = segment.back();
                if (!inGoal) {
                    bool known = false;
                    for (const Node* n : nodes_)
                        if (similar(end, n->pose)) {
                            known = true;
                            break;
                        }
                    if (known) continue;
                }
                auto* n = new Node;
                n->state = si_->allocState();
                problem_.setState(n->state, end);
                n->pose = end;
                n->parent = from;
                n->cost = from->cost;
                Pose prev = from->pose;
                for (const Pose& p : segment) n->cost += length(prev, p), prev = p;
                n->segment = std::move(segment);
                nodes_.push_back(n);
                next.push_back(n);
                if (inGoal) solution = n;
                if (endDist < approxDist) approxDist = endDist, approx = n;
            }
        }
        if (problem_.rotation)
            std::stable_sort(next.begin(), next.end(), [](const Node* a, const Node* b) { return a->cost < b->cost; });
        frontier = std::move(next);
    }
    si_->freeState(tmp);
    if (!solution && !crashed && frontier.empty()) {
        exhausted_ = true;
        OMPL_INFORM("%s: search exhausted after %zu stages, %zu pushes, %zu states", getName().c_str(), stages_,
                    pushes_, nodes_.size());
    }
    Node* end = solution ? solution : approx;
    if (end && (solution || end->parent)) addSegmentPath(end, solution != nullptr, approxDist);
    if (crashed) return ob::PlannerStatus::CRASH;
    if (solution) return ob::PlannerStatus::EXACT_SOLUTION;
    if (end && end->parent) return ob::PlannerStatus::APPROXIMATE_SOLUTION;
    return exhausted_ ? ob::PlannerStatus::ABORT : ob::PlannerStatus::TIMEOUT;
}

void DisassemblyBfs::getPlannerData(ob::PlannerData& data) const { treeData(nodes_, data); }

}  // namespace unbolt::baselines
