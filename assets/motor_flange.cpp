// motor-flange: a motor flange lifted off a shaft and four studs, its spigot out of a recess.
#include <cmath>

#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

Scenario makeMotorFlange(double c) {
    std::vector<Vec2> studs;
    for (int k = 0; k < 4; ++k) {
        const double a = 0.25 * kPi + 0.5 * kPi * k;
        studs.push_back(22.0 * Vec2(std::cos(a), std::sin(a)));
    }
    // Fixed: 80 x 80 base plate, z from -15 to 0, spigot recess 30 + 2c, 5 deep; shaft 20 x 40 standing
    // on the recess floor; four studs 6 x 20 on a 44 pitch circle.
    PartBuilder base("base");
    const Polygon2 plate = rectangle(Vec2(-40, -40), Vec2(40, 40));
    base.add(Polytope::prism(plate, -15.0, -5.0));
    base.add(plateWithHoles(plate, {roundHole(Vec2::Zero(), 15.0 + c, 48)}, -5.0, 0.0));
    base.add(cylinder(48, 10.0, RadiusKind::Inscribed, -5.0, 35.0));
    for (const auto& p : studs) base.add(cylinder(24, 3.0, RadiusKind::Inscribed, 0.0, 20.0), translation(Vec3(p.x(), p.y(), 0)));

    // Moving: flange disk 60 x 8 (bottom c above the plate), centre bore 20 + 2c, four holes 6 + 2c;
    // spigot 30 x 5 below it, bore 20 + 2c, its end c above the recess floor.
    std::vector<Hole> holes = {roundHole(Vec2::Zero(), 10.0 + c, 48)};
    for (const auto& p : studs) holes.push_back(roundHole(p, 3.0 + c, 24));
    PartBuilder flange("flange");
    flange.add(plateWithHoles(regularPolygon(64, 30.0, RadiusKind::Circumscribed), holes, c, c + 8.0));
    flange.add(tube(48, 10.0 + c, 15.0, RadiusKind::Inscribed, c - 5.0, c));

    Scenario s;
    s.scene = makeScene("motor-flange", {flange.build(), base.build()}, c);
    s.passageLength = 35.0 - (c - 5.0);
    s.referencePath = {Vec3::Zero(), Vec3(0, 0, s.passageLength + 1.0)};
    return s;
}

}  // namespace unbolt::assets::detail
