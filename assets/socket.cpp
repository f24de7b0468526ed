// socket: a hex socket lifted off a hex bolt head.
#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

Scenario makeSocket(double c) {
    // Fixed: 40 x 40 x 5 base plate (top at z = 0) and a hex bolt head 10 across flats, 7 high.
    PartBuilder base("bolt-head");
    base.add(Polytope::box(Vec3(-20, -20, -5), Vec3(20, 20, 0)));
    base.add(Polytope::prism(regularPolygon(6, 5.0, RadiusKind::Inscribed), 0.0, 7.0));

    // Moving: socket, OD 16, 25 long, bottom c above the plate. Hex drive bore 10 + 2c across flats,
    // 10 deep (the head is 7 high); a 5 mm web; a 3/8" square drive hole (9.6 across flats) on top.
    const Polygon2 outer = regularPolygon(24, 8.0, RadiusKind::Circumscribed);
    const double z0 = c;
    PartBuilder socket("socket");
    socket.add(plateWithHoles(outer, {Hole{Vec2::Zero(), regularPolygon(6, 5.0 + c, RadiusKind::Inscribed)}}, z0,
                              z0 + 10.0));
    socket.add(Polytope::prism(outer, z0 + 10.0, z0 + 15.0));
    socket.add(plateWithHoles(outer, {Hole{Vec2::Zero(), regularPolygon(4, 4.8, RadiusKind::Inscribed)}},
                              z0 + 15.0, z0 + 25.0));

    Scenario s;
    s.scene = makeScene("socket", {socket.build(), base.build()}, c);
    s.passageLength = 7.0 - c;
    s.referencePath = {Vec3::Zero(), Vec3(0, 0, 8.0)};
    return s;
}

}  // namespace unbolt::assets::detail
