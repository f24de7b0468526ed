// u-bolt: a U-bolt around a pipe, its legs through a plate.
#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

Scenario makeUBolt(double c) {
    // Pipe along y, axis at z = 26, OD 32 - 2c (a snug U-bolt: the legs' inner faces are 16 from the
    // axis, so the pipe keeps a gap c all round the U), wall 3, 80 long. Its polygon is circumscribed
    // (never outside its nominal circle).
    const double zp = 26.0;
    const double rp = 16.0 - c;
    Eigen::Isometry3d pipeFrame = Eigen::Isometry3d::Identity();
    pipeFrame.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // local z -> world y, local y -> world -z
    pipeFrame.translation() = Vec3(0, 0, zp);
    PartBuilder pipe("pipe");
    pipe.add(tube(48, rp - 3.0, rp, RadiusKind::Circumscribed, -40.0, 40.0), pipeFrame);

    // Plate 60 x 30 x 10 under the pipe (top at z = 10), holes 8 + 2c at x = +-20.
    PartBuilder plate("plate");
    plate.add(plateWithHoles(rectangle(Vec2(-30, -15), Vec2(30, 15)),
                             {roundHole(Vec2(-20, 0), 4.0 + c, 32), roundHole(Vec2(20, 0), 4.0 + c, 32)}, 0.0, 10.0));

    // Moving: legs 8 x 50 at x = +-20 (top at the bend centre z = zp), bend = half ring of centreline
    // radius 20 about the pipe axis; the bend's inner surface is inscribed (>= 16 from the axis).
    PartBuilder ubolt("u-bolt");
    for (double x : {-20.0, 20.0})
        ubolt.add(cylinder(32, 4.0, RadiusKind::Inscribed, zp - 50.0, zp), translation(Vec3(x, 0, 0)));
    const Polygon2 section = regularPolygon(32, 4.0, RadiusKind::Inscribed, 0.0, Vec2(20.0, 0.0));
    ubolt.add(ringSegments(section, 0.0, kPi, 24, true), ringInXz(Vec3(0, 0, zp)));

    Scenario s;
    s.scene = makeScene("u-bolt", {ubolt.build(), plate.build(), pipe.build()}, c);
    // Lift the legs out of the holes (their ends are at zp - 50 = -24, the plate top at 10), then slide
    // along the pipe past its end (pipe to y = 40, wire half-width 4).
    const double lift = 10.0 - (zp - 50.0) + 1.0;
    s.passageLength = lift - 1.0;
    s.referencePath = {Vec3::Zero(), Vec3(0, 0, lift), Vec3(0, 45.0, lift)};
    return s;
}

}  // namespace unbolt::assets::detail
