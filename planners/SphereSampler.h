#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <ompl/util/RandomNumbers.h>

namespace unbolt::planners {

/// Batches of points on the sphere of radius r around a centre in R^N (the paper's
/// SampleSphere): a circle in 2-D, a sphere in 3-D.
///
/// A batch alternates element by element between a uniform direction (normalised
/// Gaussian vector) and a point of a jittered Fibonacci lattice of ceil(n/2) points.
/// Lattice jitter: each point's azimuth is perturbed by U(-jitter, jitter); in 3-D its
/// height z is also drawn uniformly inside its own equal-area band, so the lattice moves
/// between batches while keeping its equal-area layout. For N > 3 no Fibonacci lattice
/// is defined and every direction is uniform; for N = 1 the directions are +-1.
class SphereSampler {
public:
    static constexpr double kDefaultJitter = 0.39269908169872414;  // pi / 8, the paper's p_fibo-jitter

    explicit SphereSampler(unsigned int dimension, double fiboJitter = kDefaultJitter);

    unsigned int dimension() const { return dim_; }
    double fiboJitter() const { return jitter_; }
    void setFiboJitter(double jitter) { jitter_ = jitter; }

    /// Appends n points of the sphere of radius `radius` around `centre` to `out`.
    void sampleBatch(const Eigen::VectorXd& centre, double radius, std::size_t n, std::vector<Eigen::VectorXd>& out);

    /// One uniformly distributed unit vector.
    Eigen::VectorXd uniformDirection();
    /// Point k (0 <= k < m) of a jittered Fibonacci lattice of m points, as a unit vector.
    Eigen::VectorXd fibonacciDirection(std::size_t k, std::size_t m);

private:
    unsigned int dim_;
    double jitter_;
    ompl::RNG rng_;
};

}  // namespace unbolt::planners
