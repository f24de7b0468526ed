#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <ompl/util/RandomNumbers.h>

namespace unbolt::planners {

/// The principal escape direction of the valid samples around the start, and uniform
/// samples in a cylinder around it (the paper's Alg. 2).
///
/// All vectors are offsets from the start in the translation subspace (R^N).
/// - Axis: principal eigenvector of the second-moment matrix of the offsets taken about
///   the START, not about their mean. Valid samples of a blind bore form a single cap at
///   +axis; centring would remove exactly the direction we look for and leave the cap's
///   lateral spread as the "principal" one.
/// - Sign: the first axis points towards the mean offset (so "positive" is where most
///   valid samples are); every recomputation flips the new axis if dot(new, old) < 0.
/// - Isotropic fallback (not in the paper): when the largest eigenvalue is below
///   `isotropyRatio` times the second largest, the cloud has no principal direction
///   (e.g. the valid half-sphere of a peg resting on a blind bore's bottom: its second
///   moment about the start is isotropic) and the axis is the mean offset's direction.
/// - Radius R: the `radiusQuantile` quantile of the offsets' distances orthogonal to the
///   axis (1.0 = the largest), but at least `radiusFloor` (absolute length).
class PcaCylinderSampler {
public:
    explicit PcaCylinderSampler(unsigned int dimension);

    unsigned int dimension() const { return dim_; }

    void setRadiusQuantile(double q);
    double radiusQuantile() const { return quantile_; }
    void setRadiusFloor(double floor) { floor_ = floor; }
    /// 1.0 disables the isotropic fallback.
    void setIsotropyRatio(double ratio) { isotropyRatio_ = ratio; }
    double isotropyRatio() const { return isotropyRatio_; }
    /// True if the last recompute() used the mean direction (isotropic fallback).
    bool usedMeanDirection() const { return usedMean_; }
    double radiusFloor() const { return floor_; }

    /// Forgets samples and axis.
    void clear();
    /// Accumulates one valid offset (O(N^2)); call recompute() to update axis and radius.
    void addSample(const Eigen::VectorXd& offset);
    /// Recomputes axis (sign-consistent with the previous one) and radius. O(|V| + N^3).
    void recompute();

    std::size_t sampleCount() const { return offsets_.size(); }
    bool hasAxis() const { return hasAxis_; }
    /// Unit axis. Without samples: the first unit vector.
    const Eigen::VectorXd& axis() const { return axis_; }
    /// Cylinder radius R.
    double radius() const { return radius_; }
    /// Eigenvalues of the second-moment matrix, ascending (diagnostics).
    const Eigen::VectorXd& eigenvalues() const { return eigenvalues_; }
    /// Eigenvectors of the second-moment matrix as columns, the principal one first (descending eigenvalues).
    const Eigen::MatrixXd& eigenvectors() const { return eigenvectors_; }

    /// Uniform sample in the cylinder of radius R around direction * axis, height in
    /// [hmin, hmax]: h ~ U(hmin, hmax), radial offset R u^(1/(N-1)) along a uniform
    /// direction of the axis' orthogonal complement. direction is +1 or -1. `height`
    /// (optional) receives h, the r_sample of Alg. 3.
    Eigen::VectorXd sample(int direction, double hmin, double hmax, double* height = nullptr);

    /// Orthonormal basis (N x (N-1)) of the orthogonal complement of a unit vector.
    static Eigen::MatrixXd orthonormalComplement(const Eigen::VectorXd& axis);

private:
    unsigned int dim_;
    double quantile_{1.0};
    double floor_{0.0};
    double isotropyRatio_{1.5};
    bool usedMean_{false};
    std::vector<Eigen::VectorXd> offsets_;
    Eigen::MatrixXd moment_;  // sum of o o^T
    Eigen::VectorXd sum_;     // sum of o
    Eigen::VectorXd axis_;
    Eigen::MatrixXd basis_;   // orthonormal complement of axis_
    Eigen::VectorXd eigenvalues_;
    Eigen::MatrixXd eigenvectors_;
    double radius_{0.0};
    bool hasAxis_{false};
    ompl::RNG rng_;
};

}  // namespace unbolt::planners
