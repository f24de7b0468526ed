#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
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

/// The displacement of a state as one vector, what MAB-RRT's arms sample in.
/// - Translation: the R^N translation (TranslationView); every supported space.
/// - Rotation: the rotation vector (radians, world frame) of the SO(3) component relative to a reference
///   orientation, R^3: q = exp(v) q_ref. The translation is left as it is.
/// - Full: translation and rho x rotation vector, R^(N+3): rho (length per radian) puts both on one scale,
///   so a principal axis of it can be a screw (translate while turning).
/// Spaces with SO(3): SE3StateSpace and compounds with an SO3StateSpace component at the top level.
class DisplacementView {
public:
    enum class Mode { Translation, Rotation, Full };

    DisplacementView() = default;
    DisplacementView(const ompl::base::StateSpace* space, Mode mode);
    /// True if the space has an SO(3) component this view can address.
    static bool hasRotation(const ompl::base::StateSpace* space);

    /// The space has what the mode needs.
    bool supported() const;
    Mode mode() const { return mode_; }
    unsigned int dimension() const;
    /// Orientation the rotation vectors are relative to (the start's); identity until set.
    void setReference(const ompl::base::State* state);
    /// rho: length per radian in Full mode (1 until set).
    void setRotationScale(double lengthPerRadian) { rho_ = lengthPerRadian; }
    double rotationScale() const { return rho_; }

    Eigen::VectorXd get(const ompl::base::State* state) const;
    /// Writes the displacement; a component the mode does not cover keeps its value.
    void set(ompl::base::State* state, const Eigen::VectorXd& displacement) const;
    /// Bounds: the translation's; a rotation coordinate +-pi (x rho in Full mode).
    Eigen::VectorXd lowerBounds() const;
    Eigen::VectorXd upperBounds() const;
    /// Largest side of the translation bounds.
    double largestExtent() const { return translation_.largestExtent(); }
    const TranslationView& translationView() const { return translation_; }

private:
    Eigen::Quaterniond orientation(const ompl::base::State* state) const;
    void setOrientation(ompl::base::State* state, const Eigen::Quaterniond& q) const;

    TranslationView translation_{nullptr};
    Mode mode_{Mode::Translation};
    int so3Index_{-1};  // top-level component holding SO(3), -1 if none
    Eigen::Quaterniond reference_{Eigen::Quaterniond::Identity()};
    double rho_{1.0};
};

}  // namespace unbolt::planners
