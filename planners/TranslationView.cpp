#include "planners/TranslationView.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace unbolt::planners {

namespace ob = ompl::base;

namespace {

// Walks first subspaces until a RealVectorStateSpace is found; returns nullptr otherwise.
const ob::StateSpace* findTranslation(const ob::StateSpace* space, std::vector<unsigned int>& path) {
    while (space != nullptr) {
        if (dynamic_cast<const ob::RealVectorStateSpace*>(space) != nullptr) return space;
        if (!space->isCompound()) return nullptr;
        const auto* compound = space->as<ob::CompoundStateSpace>();
        if (compound->getSubspaceCount() == 0) return nullptr;
        path.push_back(0);
        space = compound->getSubspace(0).get();
    }
    return nullptr;
}

}  // namespace

TranslationView::TranslationView(const ob::StateSpace* space) {
    realSpace_ = findTranslation(space, path_);
    if (realSpace_ != nullptr)
        dim_ = realSpace_->getDimension();
    else
        path_.clear();
}

bool TranslationView::isSupported(const ob::StateSpace* space) {
    std::vector<unsigned int> path;
    return findTranslation(space, path) != nullptr;
}

const double* TranslationView::values(const ob::State* state) const {
    if (!supported()) throw std::logic_error("TranslationView: state space has no R^N translation subspace");
    for (unsigned int idx : path_) state = state->as<ob::CompoundState>()->components[idx];
    return state->as<ob::RealVectorStateSpace::StateType>()->values;
}

double* TranslationView::values(ob::State* state) const {
    if (!supported()) throw std::logic_error("TranslationView: state space has no R^N translation subspace");
    for (unsigned int idx : path_) state = state->as<ob::CompoundState>()->components[idx];
    return state->as<ob::RealVectorStateSpace::StateType>()->values;
}

Eigen::VectorXd TranslationView::get(const ob::State* state) const {
    const double* v = values(state);
    return Eigen::Map<const Eigen::VectorXd>(v, dim_);
}

void TranslationView::set(ob::State* state, const Eigen::VectorXd& translation) const {
    if (static_cast<unsigned int>(translation.size()) != dim_)
        throw std::invalid_argument("TranslationView::set: vector has the wrong dimension");
    double* v = values(state);
    for (unsigned int i = 0; i < dim_; ++i) v[i] = translation[i];
}

Eigen::VectorXd TranslationView::lowerBounds() const {
    const auto& b = realSpace_->as<ob::RealVectorStateSpace>()->getBounds();
    return Eigen::Map<const Eigen::VectorXd>(b.low.data(), dim_);
}

Eigen::VectorXd TranslationView::upperBounds() const {
    const auto& b = realSpace_->as<ob::RealVectorStateSpace>()->getBounds();
    return Eigen::Map<const Eigen::VectorXd>(b.high.data(), dim_);
}

double TranslationView::largestExtent() const {
    if (!supported()) return 0.0;
    return (upperBounds() - lowerBounds()).maxCoeff();
}

double TranslationView::distance(const ob::State* a, const ob::State* b) const {
    const double* va = values(a);
    const double* vb = values(b);
    double sum = 0.0;
    for (unsigned int i = 0; i < dim_; ++i) sum += (va[i] - vb[i]) * (va[i] - vb[i]);
    return std::sqrt(sum);
}

}  // namespace unbolt::planners
