// The buzz-wire: a ring threaded on a wire bent in 3-D, ridden round every bend and off the free end.
//
// The wire (an octagon of circumscribed radius 1) rises from a base plate along z and bends four times by 35 deg,
// about axes that alternate between x and y and change sign, so its five legs do not lie in one plane. The ring
// (16 segments, inner radius 1 + c, outer 3.5, 1 thick) starts round the first leg. At a bend the ring, centred at
// the joint, is turned to the bisector of the two legs; the wire's section in its plane is then the leg's
// section stretched by 1 / cos(17.5 deg) and shifted by up to its half thickness x tan(17.5 deg) (the legs
// leave the ring's faces on one side), so the ring is centred at a quarter thickness x tan(17.5 deg) off the
// joint. Turning on and off the bisector takes a little more: the ring's inner radius is 1.2 + c (c + 0.2 of
// play on the legs), so that the narrowest gap of the reference path, at the bends, is about c.
#include <cmath>

#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

Scenario makeBuzzWire(double c) {
    // Round a bend the reference path leaves about 0.2 less than on a leg: the ring's inner radius is 1.2 + c,
    // so the narrowest gap on the way (at the bends) is the clearance c.
    const double wire = 1.0, inner = wire + 0.2 + c, outerR = inner + 2.5, thick = 1.0, bend = 35.0 * kPi / 180.0;
    const double start = 5.0;  // the ring's centre on the first leg
    // The legs' directions and lengths.
    const Vec3 axes[4] = {Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitX(), -Vec3::UnitY()};
    const double lengths[5] = {14.0, 10.0, 10.0, 10.0, 12.0};
    std::vector<Vec3> dirs = {Vec3::UnitZ()};
    for (const auto& a : axes) dirs.push_back(Eigen::AngleAxisd(bend, a) * dirs.back());
    std::vector<Vec3> points = {Vec3(0, 0, -2.0)};  // from inside the base
    for (int i = 0; i < 5; ++i) points.push_back(points.back() + dirs[i] * (lengths[i] + (i == 0 ? 2.0 : 0.0)));

    PartBuilder fixed("bent-wire");
    fixed.add(Polytope::box(Vec3(-15, -15, -4), Vec3(15, 15, 0)));
    fixed.add(polylineTube(points, wire, 8));

    PartBuilder ring("ring");
    const Polygon2 section = rectangle(Vec2(inner, -0.5 * thick), Vec2(outerR, 0.5 * thick));
    ring.add(ringSegments(section, 0.0, 2.0 * kPi, 16, true), translation(Vec3(0, 0, start)));

    Scenario s = rotationScenario("buzz-wire", {ring.build(), fixed.build()}, c, 0.0);
    const Vec3 home(0, 0, start);
    auto at = [&](const Eigen::Quaterniond& q, const Vec3& where) { return placedAbout(*s.scene, q, home, where); };
    s.referencePoses = {Pose{}};
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // takes z to the current leg's direction
    const double off = thick * std::tan(0.5 * bend), approach = 0.5 * thick + 2.0 * wire * std::sin(bend);
    double travelled = 0.0;
    for (std::size_t j = 1; j + 1 < points.size(); ++j) {  // joint j between legs j - 1 and j
        const Vec3 d0 = dirs[j - 1], d1 = dirs[j], b = (d0 + d1).normalized();
        const Vec3 n = (d1 - d0).normalized();  // in the bend's plane, towards the new leg
        s.referencePoses.push_back(at(q, points[j] - approach * d0));
        const Eigen::Quaterniond qb = Eigen::Quaterniond::FromTwoVectors(d0, b) * q;
        s.referencePoses.push_back(at(qb, points[j] + 0.25 * off * n));
        q = Eigen::Quaterniond::FromTwoVectors(b, d1) * qb;
        s.referencePoses.push_back(at(q, points[j] + approach * d1));
        travelled += (points[j] - points[j - 1]).norm();
    }
    const Vec3 tip = points.back(), d = dirs.back();
    s.referencePoses.push_back(at(q, tip + (0.5 * thick + 1.0) * d));
    s.referencePoses.push_back(at(q, tip + (outerR + 6.0) * d + Vec3(0, 0, outerR + 4.0)));
    s.passageLength = travelled + (tip - points[points.size() - 2]).norm();
    return s;
}

}  // namespace unbolt::assets::detail
