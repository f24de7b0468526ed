// The twisting puzzles' list (Scenarios.h: puzzleScenarios) and the tube along a polyline they share.
#include <cmath>

#include "assets/detail/Builtin.h"

namespace unbolt::assets {

namespace detail {

std::vector<Polytope> polylineTube(const std::vector<Vec3>& points, double radius, int segments, const Vec3& up) {
    std::vector<Polytope> out;
    const std::size_t legs = points.size() < 2 ? 0 : points.size() - 1;
    auto dir = [&](std::size_t i) { return Vec3((points[i + 1] - points[i]).normalized()); };
    for (std::size_t i = 0; i < legs; ++i) {
        const Vec3 d = dir(i);
        const double length = (points[i + 1] - points[i]).norm();
        // Long enough past each joint for the mitre cut (bends up to about 140 deg), square at a free end.
        const double ext = 3.0 * radius;
        Eigen::Isometry3d frame = alongAxis(d, points[i]);
        if (up.cross(d).norm() > 1e-9) {  // the section's first face normal across both the leg and `up`
            frame.linear().col(0) = up.cross(d).normalized();
            frame.linear().col(1) = d.cross(Vec3(frame.linear().col(0)));
        }
        Polytope leg = cylinder(segments, radius, RadiusKind::Circumscribed, i > 0 ? -ext : 0.0,
                                i + 1 < legs ? length + ext : length)
                           .transformed(frame);
        // Mitre cuts: keep m . x >= m . p_i at the start, m . x <= m . p_{i+1} at the end (m: the bisector).
        if (i > 0) leg = leg.clipped(-(dir(i - 1) + d).normalized(), -(dir(i - 1) + d).normalized().dot(points[i]));
        if (i + 1 < legs) leg = leg.clipped((d + dir(i + 1)).normalized(), (d + dir(i + 1)).normalized().dot(points[i + 1]));
        out.push_back(leg);
    }
    return out;
}

}  // namespace detail

const std::vector<ScenarioInfo>& puzzleScenarios() {
    static const std::vector<ScenarioInfo> list = {
        {"alpha", "two identical tubes (square section 2 x 2) each bent like the letter alpha (a 270 deg loop of 9 legs "
                  "between two crossing tails 2 + 2c apart), hooked together: slide one along the other's loop, "
                  "squeeze its tube between the crossing tails, and off the tail",
         0.2, 0.5, detail::makeAlphaPuzzle, true, 0.1},
        {"trap", "square rod 3 x 3 x 20 lying in a closed side pocket (c around it) of a 24 mm cubic chamber whose "
                 "only exit is a funnel narrowing to a 3 + 2c throat: slide out of the pocket, lift, stand up, leave "
                 "through the funnel",
         0.1, 0.5, detail::makeTrapPuzzle, true, 0.05},
        {"buzz-wire", "ring (inner radius 1.2 + c, 1 thick) threaded on a wire (octagon, radius 1) bent in 3-D at four "
                      "35 deg bends: ride the wire round every bend (c of play there) and off its free end",
         0.1, 1.0, detail::makeBuzzWire, true, 0.05},
        {"twisted-slot", "flat plate 10 x 2 x 3 in a slot (10 + 2c by 2 + 2c) whose section turns along its 42 mm: "
                         "straight, +60 deg over 12 mm, straight, -90 deg over 12 mm, straight (two helices of "
                         "opposite hand)",
         0.1, 0.5, detail::makeTwistedSlot, true, 0.05},
    };
    return list;
}

}  // namespace unbolt::assets
