#include "planners/SphereSampler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace unbolt::planners {

namespace {
constexpr double kPi = 3.14159265358979323846;
const double kGoldenAngle = kPi * (3.0 - std::sqrt(5.0));  // 2 pi / phi^2
}  // namespace

SphereSampler::SphereSampler(unsigned int dimension, double fiboJitter) : dim_(dimension), jitter_(fiboJitter) {
    if (dim_ == 0) throw std::invalid_argument("SphereSampler: dimension must be at least 1");
}

Eigen::VectorXd SphereSampler::uniformDirection() {
    Eigen::VectorXd v(dim_);
    if (dim_ == 1) {
        v[0] = rng_.uniformBool() ? 1.0 : -1.0;
        return v;
    }
    double norm = 0.0;
    do {
        for (unsigned int i = 0; i < dim_; ++i) v[i] = rng_.gaussian01();
        norm = v.norm();
    } while (norm < 1e-12);
    return v / norm;
}

Eigen::VectorXd SphereSampler::fibonacciDirection(std::size_t k, std::size_t m) {
    if (dim_ != 2 && dim_ != 3) return uniformDirection();  // no lattice outside 2-D / 3-D
    const double jitter = jitter_ > 0.0 ? rng_.uniformReal(-jitter_, jitter_) : 0.0;
    Eigen::VectorXd v(dim_);
    if (dim_ == 2) {
        const double angle = 2.0 * kPi * (static_cast<double>(k) + 0.5) / static_cast<double>(m) + jitter;
        v << std::cos(angle), std::sin(angle);
        return v;
    }
    // 3-D: equal-area bands in z, golden-angle azimuths.
    const double offset = jitter_ > 0.0 ? rng_.uniform01() : 0.5;
    const double z = 1.0 - 2.0 * (static_cast<double>(k) + offset) / static_cast<double>(m);
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = kGoldenAngle * static_cast<double>(k) + jitter;
    v << rho * std::cos(phi), rho * std::sin(phi), z;
    return v;
}

void SphereSampler::sampleBatch(const Eigen::VectorXd& centre, double radius, std::size_t n,
                                std::vector<Eigen::VectorXd>& out) {
    if (static_cast<unsigned int>(centre.size()) != dim_)
        throw std::invalid_argument("SphereSampler::sampleBatch: centre has the wrong dimension");
    const std::size_t latticeSize = (n + 1) / 2;
    out.reserve(out.size() + n);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::VectorXd dir = (i % 2 == 0) ? uniformDirection() : fibonacciDirection(i / 2, latticeSize);
        out.push_back(centre + radius * dir);
    }
}

}  // namespace unbolt::planners
