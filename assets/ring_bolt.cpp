// ring-bolt: a ring bolt out of a plate with bore and counterbore.
#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

Scenario makeRingBolt(double c) {
    // Fixed: 60 x 60 plate, 30 thick (z from 0 to 30): bore 10 + 2c, counterbore 18 + 3c x 4 on top.
    const Polygon2 outer = rectangle(Vec2(-30, -30), Vec2(30, 30));
    PartBuilder plate("plate");
    plate.add(plateWithHoles(outer, {roundHole(Vec2::Zero(), 5.0 + c, 32)}, 0.0, 26.0));
    plate.add(plateWithHoles(outer, {roundHole(Vec2::Zero(), 9.0 + 1.5 * c, 48)}, 26.0, 30.0));

    // Moving: collar 18 x 4 seated c above the counterbore floor, shank 10 x 35 below it, a ring of
    // outer diameter 40 (wire 8, centreline radius 16) in the xz-plane on top, 0.5 mm into the collar.
    const double collar0 = 26.0 + c, collar1 = collar0 + 4.0;
    PartBuilder bolt("ring-bolt");
    bolt.add(cylinder(48, 9.0, RadiusKind::Inscribed, collar0, collar1));
    bolt.add(cylinder(32, 5.0, RadiusKind::Inscribed, collar0 - 35.0, collar0));
    const Polygon2 wire = regularPolygon(16, 4.0, RadiusKind::Circumscribed, 0.0, Vec2(16.0, 0.0));
    std::vector<Polytope> ring;
    for (const auto& p : ringSegments(wire, -0.5 * kPi, 1.5 * kPi, 32, false)) ring.push_back(p.transformed(ringInXz()));
    const double lowest = zRange(ring).first;
    bolt.add(ring, translation(Vec3(0, 0, collar1 - 0.5 - lowest)));

    Scenario s;
    s.scene = makeScene("ring-bolt", {bolt.build(), plate.build()}, c);
    s.passageLength = 30.0 - (collar0 - 35.0);
    s.referencePath = {Vec3::Zero(), Vec3(0, 0, s.passageLength + 1.0)};
    return s;
}

}  // namespace unbolt::assets::detail
