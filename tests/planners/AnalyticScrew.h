#pragma once
// An analytic nut on a bolt (SE(3)) for the screw-walk tests: no Bullet, no core.
#include <array>

#include "AnalyticProblems.h"

namespace unbolt::planners::test {

/// A nut on a threaded bolt as a point body (lengths in `unit`s of a millimetre, radians), the whole scene
/// turned by R (row-major): in the bolt's frame (l = R^T x, rotation vector R^T v) the nut is valid when
/// l_z >= depth (off the bolt), or |l_x|, |l_y| <= c, its tilt <= cAngle, l_z >= -pitch (the bottom) and
/// l_z is within `axialPlay` of the thread's helix l_z = pitch (phi / 2 pi + k) for some integer k (phi: its
/// turn about l_z). Unscrewing: +phi with a rise of pitch phi / 2 pi; `turns` turns reach depth = turns x
/// pitch (the goal). With axialPlay < pitch / 2 no pure translation from the start reaches the goal.
struct ScrewSpec {
    double pitch{3.0};
    double clearance{0.05};
    double axialPlay{0.3};
    double cAngle{0.02};
    double turns{3.0};
    double unit{1.0};  ///< 1e-3: the same problem in metres
    std::array<double, 9> rotation{identityRotation()};
};
bool screwFree(const ScrewSpec& spec, const double* x, const double* rotationVector);
AnalyticProblem makeScrew(const ScrewSpec& spec = ScrewSpec{});

}  // namespace unbolt::planners::test
