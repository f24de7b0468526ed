// The alpha puzzle: two identical tubes, each bent like the letter alpha, hooked together.
//
// One alpha, in its own frame (plan xy, height z): two straight strands crossing at right angles at X = 0, joined
// by a loop of 270 deg (nine straight legs on a circle of radius 7 tangent to both strands). Strand 1 (tail T1
// through X to the loop) lies at height 0, the loop rises (level over its top three legs), strand 2 (from the loop through X to tail T2)
// lies at height H = 4 r + 2 c: at X the strands are 2 r + 2 c apart, room for the other tube (section radius r)
// with c above and below. The fixed alpha lies flat; the moving one hangs from it, its loop round the fixed
// one's loop, its topmost leg just above the fixed tube. To separate them the moving alpha rides the fixed loop
// back to strand 1 (turning with it through 135 deg), settles to the height of the gap, squeezes its top leg
// between the crossing strands, and leaves over the end of tail T1.
#include <cmath>

#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

namespace {

struct Alpha {
    std::vector<Vec3> points;  ///< the tube's polyline: T1, the loop's ten vertices, T2
    Vec3 top;                  ///< midpoint of the loop's topmost leg (the one opposite X)
};

Alpha alphaCurve(double rho, double tail, double height) {
    const double d = rho * std::sqrt(2.0);  // X to the loop's centre: the strands touch the circle at right angles
    const Vec2 centre(0, d), u1 = Vec2(-1, 1).normalized(), u2 = Vec2(-1, -1).normalized();
    Alpha a;
    const Vec2 t1 = -tail * u1, t2 = tail * u2;
    a.points.emplace_back(t1.x(), t1.y(), 0.0);
    // The loop's heights (fractions of `height`) at its vertices: rising, level over the three top legs (their
    // joints bend in one plane, so the square sections match there), rising again.
    const double rise[10] = {0.0, 1.0 / 6, 2.0 / 6, 0.5, 0.5, 0.5, 0.5, 4.0 / 6, 5.0 / 6, 1.0};
    for (int k = 0; k < 10; ++k) {  // 225 deg down to -45 deg: clockwise over the top
        const double ang = (225.0 - 30.0 * k) * kPi / 180.0;
        const Vec2 p = centre + rho * Vec2(std::cos(ang), std::sin(ang));
        a.points.emplace_back(p.x(), p.y(), height * rise[k]);
    }
    a.points.emplace_back(t2.x(), t2.y(), height);
    a.top = 0.5 * (a.points[5] + a.points[6]);  // the leg from 105 to 75 deg
    return a;
}

/// The rigid motion taking the alpha frame to the hanging pose: its loop in the vertical plane across `rail`
/// (horizontal), apex up, the top leg's midpoint at `where`.
Eigen::Isometry3d hanging(const Alpha& a, const Vec3& rail, const Vec3& where) {
    const Vec3 e = Vec3(rail.x(), rail.y(), 0.0).normalized(), up = Vec3::UnitZ(), across = up.cross(e);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear().col(0) = across;
    T.linear().col(1) = up;
    T.linear().col(2) = e;
    T.translation() = where - T.linear() * a.top;
    return T;
}

/// The pose (Scene.h) that moves the part from its assembled placement `assembled` to `placed`.
Pose poseBetween(const Scene& scene, const Eigen::Isometry3d& assembled, const Eigen::Isometry3d& placed) {
    const Eigen::Isometry3d rel = placed * assembled.inverse();
    const Vec3 c = scene.rotationCenter();
    Pose p;
    p.rotation = Eigen::Quaterniond(rel.linear());
    p.translation = rel * c - c;
    return p;
}

}  // namespace

Scenario makeAlphaPuzzle(double c) {
    const double r = 1.0, rho = 7.0, tail = 10.0, h = 4.0 * r + 2.0 * c, hang = 1.0;
    const Alpha a = alphaCurve(rho, tail, h);
    const auto& p = a.points;  // p[1] = TL (strand 1 meets the loop), p[10] = TR, p[0] = T1

    // Waypoints of the moving alpha's top leg over the fixed rail: the rail point, the rail's direction there and
    // the gap between the tubes (loose on the loop, c from the loop's start on).
    struct Way {
        Vec3 at, dir;
        double gap;
    };
    auto legDir = [&](std::size_t i) { return Vec3(p[i + 1] - p[i]).normalized(); };
    std::vector<Way> ways;
    ways.push_back({0.5 * (p[5] + p[6]), legDir(5), hang});  // the start, over the fixed loop's top leg
    for (std::size_t k = 5; k >= 1; --k) {                    // back along the loop to TL
        const Vec3 bis = (legDir(k - 1) + legDir(k)).normalized();
        ways.push_back({p[k], bis, hang});
    }
    const Vec3 u1 = legDir(0);
    ways.push_back({p[1] - 2.0 * u1, u1, hang});  // on strand 1, still loose
    ways.push_back({p[1] - 4.0 * u1, u1, c});     // lowered to the gap
    ways.push_back({p[0] - 1.0 * u1, u1, c});     // through X, past it along tail T1
    ways.push_back({p[0] - (h + 4.0 * r + 2.0) * u1, u1, c});  // over the tail's end
    ways.push_back({p[0] - 40.0 * u1, u1, c});                  // away

    auto place = [&](const Way& w) { return hanging(a, w.dir, w.at + (2.0 * r + w.gap) * Vec3::UnitZ()); };
    const Eigen::Isometry3d assembled = place(ways.front());
    PartBuilder fixed("alpha-fixed"), moving("alpha-moving");
    // Square tubes (half width r), their flats horizontal where the strands cross: the gap there is exactly c.
    fixed.add(polylineTube(p, r * std::sqrt(2.0), 4, Vec3::UnitZ()));
    moving.add(polylineTube(p, r * std::sqrt(2.0), 4, Vec3::UnitZ()), assembled);

    Scenario s = rotationScenario("alpha", {moving.build(), fixed.build()}, c, 0.0);
    for (const auto& w : ways) s.referencePoses.push_back(poseBetween(*s.scene, assembled, place(w)));
    s.referencePoses.front() = Pose{};
    s.passageLength = (p[0] - p[1]).norm();
    return s;
}

}  // namespace unbolt::assets::detail
