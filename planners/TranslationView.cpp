#include "planners/TranslationView.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

namespace unbolt::planners {

namespace ob = ompl::base;

namespace {

// Walks first subspaces until a RealVectorStateSpace is found; returns nullptr otherwise.
int findRotation(const ob::StateSpace* space) {
    if (space == nullptr || !space->isCompound()) return -1;
    const auto* compound = space->as<ob::CompoundStateSpace>();
    for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
        if (dynamic_cast<const ob::SO3StateSpace*>(compound->getSubspace(i).get()) != nullptr) return static_cast<int>(i);
    return -1;
}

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
    if (space == nullptr) return;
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

DisplacementView::DisplacementView(const ob::StateSpace* space, Mode mode)
    : translation_(space), mode_(mode), so3Index_(findRotation(space)) {}

bool DisplacementView::hasRotation(const ob::StateSpace* space) { return findRotation(space) >= 0; }

bool DisplacementView::supported() const {
    switch (mode_) {
        case Mode::Translation: return translation_.supported();
        case Mode::Rotation: return so3Index_ >= 0;
        case Mode::Full: return translation_.supported() && so3Index_ >= 0;
    }
    return false;
}

unsigned int DisplacementView::dimension() const {
    switch (mode_) {
        case Mode::Translation: return translation_.dimension();
        case Mode::Rotation: return 3;
        case Mode::Full: return translation_.dimension() + 3;
    }
    return 0;
}

Eigen::Quaterniond DisplacementView::orientation(const ob::State* state) const {
    const auto* r = state->as<ob::CompoundState>()->components[so3Index_]->as<ob::SO3StateSpace::StateType>();
    return Eigen::Quaterniond(r->w, r->x, r->y, r->z);
}

void DisplacementView::setOrientation(ob::State* state, const Eigen::Quaterniond& q) const {
    auto* r = state->as<ob::CompoundState>()->components[so3Index_]->as<ob::SO3StateSpace::StateType>();
    const Eigen::Quaterniond n = q.normalized();
    r->w = n.w();
    r->x = n.x();
    r->y = n.y();
    r->z = n.z();
}

void DisplacementView::setReference(const ob::State* state) {
    if (so3Index_ >= 0) reference_ = orientation(state);
}

Eigen::VectorXd DisplacementView::get(const ob::State* state) const {
    if (mode_ == Mode::Translation) return translation_.get(state);
    const Eigen::AngleAxisd aa(orientation(state) * reference_.conjugate());
    double angle = aa.angle();
    Eigen::Vector3d axis = aa.axis();
    if (angle > M_PI) {  // the shorter way round
        angle = 2.0 * M_PI - angle;
        axis = -axis;
    }
    const Eigen::Vector3d rv = angle * axis;
    if (mode_ == Mode::Rotation) return rv;
    const unsigned int n = translation_.dimension();
    Eigen::VectorXd out(n + 3);
    out.head(n) = translation_.get(state);
    out.tail(3) = rho_ * rv;
    return out;
}

void DisplacementView::set(ob::State* state, const Eigen::VectorXd& d) const {
    if (static_cast<unsigned int>(d.size()) != dimension())
        throw std::invalid_argument("DisplacementView::set: vector has the wrong dimension");
    if (mode_ == Mode::Translation) {
        translation_.set(state, d);
        return;
    }
    Eigen::Vector3d rv = d.tail(3);
    if (mode_ == Mode::Full) {
        translation_.set(state, d.head(translation_.dimension()));
        rv /= rho_;
    }
    const double angle = rv.norm();
    const Eigen::Quaterniond turn =
        angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rv / angle)) : Eigen::Quaterniond::Identity();
    setOrientation(state, turn * reference_);
}

Eigen::VectorXd DisplacementView::lowerBounds() const {
    if (mode_ == Mode::Translation) return translation_.lowerBounds();
    if (mode_ == Mode::Rotation) return Eigen::VectorXd::Constant(3, -M_PI);
    Eigen::VectorXd out(dimension());
    out.head(translation_.dimension()) = translation_.lowerBounds();
    out.tail(3).setConstant(-M_PI * rho_);
    return out;
}

Eigen::VectorXd DisplacementView::upperBounds() const {
    if (mode_ == Mode::Translation) return translation_.upperBounds();
    if (mode_ == Mode::Rotation) return Eigen::VectorXd::Constant(3, M_PI);
    Eigen::VectorXd out(dimension());
    out.head(translation_.dimension()) = translation_.upperBounds();
    out.tail(3).setConstant(M_PI * rho_);
    return out;
}

}  // namespace unbolt::planners
