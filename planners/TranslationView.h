#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>

namespace unbolt::planners {

/// Reads and writes the translation vector of an OMPL state.
///
/// Supported spaces: RealVectorStateSpace (every dimension is translation), and any
/// compound space whose first subspace (recursively) is a RealVectorStateSpace, which
/// covers SE2StateSpace, SE3StateSpace and user compounds such as R^N x SO(3).
class TranslationView {
public:
    /// Builds a view; supported() tells whether the space has a translation part.
    explicit TranslationView(const ompl::base::StateSpace* space);

    /// True if the space has a translation subspace this view can address.
    static bool isSupported(const ompl::base::StateSpace* space);

    bool supported() const { return realSpace_ != nullptr; }
    unsigned int dimension() const { return dim_; }

    Eigen::VectorXd get(const ompl::base::State* state) const;
    void set(ompl::base::State* state, const Eigen::VectorXd& translation) const;

    /// Lower / upper bounds of the translation subspace.
    Eigen::VectorXd lowerBounds() const;
    Eigen::VectorXd upperBounds() const;
    /// Largest side of the translation bounds (the default scene scale L).
    double largestExtent() const;
    /// Euclidean distance of the translation parts of two states.
    double distance(const ompl::base::State* a, const ompl::base::State* b) const;

private:
    const double* values(const ompl::base::State* state) const;
    double* values(ompl::base::State* state) const;

    std::vector<unsigned int> path_;  // component indices from the root to the R^N subspace
    const ompl::base::StateSpace* realSpace_{nullptr};
    unsigned int dim_{0};
};

}  // namespace unbolt::planners
