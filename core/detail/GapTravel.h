#pragma once
// Private to core/: the travel a gap allows that closes at a first-order rate plus a curvature term.
#include <cmath>
#include <limits>

namespace unbolt::detail {

/// Largest s >= 0 with g - rate s - k s^2 >= -limit (k >= 0), infinity when it holds for every s, -1 when it fails
/// at s = 0.
inline double gapTravel(double g, double rate, double k, double limit) {
    const double c = g + limit;
    if (c < 0) return -1.0;
    if (k <= 0) return rate > 0 ? c / rate : std::numeric_limits<double>::infinity();
    const double root = std::sqrt(rate * rate + 4 * k * c);
    return rate < 0 ? (root - rate) / (2 * k) : (root + rate > 0 ? 2 * c / (root + rate) : 0.0);
}

}  // namespace unbolt::detail
