#include "planners/mabrrt/Tree.h"

#include <chrono>
#include <utility>

#include <ompl/tools/config/SelfConfig.h>

namespace unbolt::planners::mabrrt {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

Tree::Tree(ompl::base::SpaceInformationPtr si, Counters& counters) : si_(std::move(si)), counters_(&counters) {}

Tree::~Tree() { clear(); }

void Tree::setup(const ompl::base::Planner* planner) {
    if (!nn_) nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(planner));
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b) { return si_->distance(a->state, b->state); });
}

void Tree::clear() {
    for (Motion* m : motions_) {
        if (m->state != nullptr) si_->freeState(m->state);
        delete m;
    }
    motions_.clear();
    if (nn_) nn_->clear();
    root_ = nullptr;
    goalMotion_ = nullptr;
}

Motion* Tree::add(const ompl::base::State* state, Motion* parent, int tag) {
    auto* m = new Motion;
    m->state = si_->allocState();
    si_->copyState(m->state, state);
    m->parent = parent;
    m->tag = tag;
    nn_->add(m);
    motions_.push_back(m);
    if (parent == nullptr && root_ == nullptr) root_ = m;
    return m;
}

bool Tree::checkGoal(Motion* motion) {
    const auto t0 = Clock::now();
    ++counters_->stats.goalTests;
    const bool ok = goal_->isSatisfied(motion->state);
    counters_->stats.goalSeconds += since(t0);
    if (!ok) return false;
    if (goalMotion_ == nullptr) goalMotion_ = motion;
    return true;
}

}  // namespace unbolt::planners::mabrrt
