// eye-bolt: an eye bolt pulled out of a through-bore.
#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

Scenario makeEyeBolt(double c) {
    // Fixed: 40 x 40 x 30 block, through-bore 8 + 2c along z (z from 0 to 30).
    PartBuilder block("block");
    block.add(plateWithHoles(rectangle(Vec2(-20, -20), Vec2(20, 20)), {roundHole(Vec2::Zero(), 4.0 + c, 32)}, 0.0,
                             30.0));

    // Moving: a DIN 580 style eye bolt: collar 20 x 4 seated c above the block, the 8 mm shank, 40 long,
    // below it, the eye (outer 30, wire 6: centreline radius 12) in the xz-plane on top, 1 mm into the
    // collar.
    const double collar0 = 30.0 + c, collar1 = collar0 + 4.0;
    const Polygon2 wire = regularPolygon(12, 3.0, RadiusKind::Circumscribed, 0.0, Vec2(12.0, 0.0));
    std::vector<Polytope> ring;
    for (const auto& p : ringSegments(wire, -0.5 * kPi, 1.5 * kPi, 24, false)) ring.push_back(p.transformed(ringInXz()));
    const double lowest = zRange(ring).first;
    PartBuilder bolt("eye-bolt");
    bolt.add(cylinder(32, 4.0, RadiusKind::Inscribed, collar0 - 40.0, collar0));
    bolt.add(cylinder(32, 10.0, RadiusKind::Circumscribed, collar0, collar1));
    bolt.add(ring, translation(Vec3(0, 0, collar1 - 1.0 - lowest)));

    Scenario s;
    s.scene = makeScene("eye-bolt", {bolt.build(), block.build()}, c);
    s.passageLength = 30.0 - (collar0 - 40.0);
    s.referencePath = {Vec3::Zero(), Vec3(0, 0, s.passageLength + 1.0)};
    return s;
}

}  // namespace unbolt::assets::detail
