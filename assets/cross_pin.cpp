// cross-pin: a pin through the cross-bore of a tube with a fused inner rod.
#include <cmath>

#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

namespace {

/// Clips by the planes of a convex polygon given in the (y, z) plane (keeps the prism along x over it).
Polytope clipToYzPolygon(Polytope p, const Polygon2& poly) {
    for (std::size_t i = 0; i < poly.size() && !p.empty(); ++i) {
        const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
        const Vec3 n(0.0, e.y(), -e.x());
        p = p.clipped(n, Vec2(e.y(), -e.x()).dot(poly[i]));
    }
    return p;
}

}  // namespace

Scenario makeCrossPin(double c) {
    // Tube OD 20 / ID 14 along x (x from -30 to 30) with a D14 rod fused inside; a cross-bore 5 + 2c
    // along z through both (20 mm long). Tube and rod are fused into one rigid body, so they are one
    // fixed part: the ID 14 interface is internal and has no collision meaning. Splitting the wall into
    // tube and rod pieces along it would cut the wedges around the cross-bore into slivers (< 0.03 mm
    // measured), which would make the motion validator's step tiny.
    const int boreSegments = 24;
    const Hole bore = roundHole(Vec2::Zero(), 2.5 + c, boreSegments);
    const double halfLength = 30.0;
    // One wedge around the cross-bore per bore segment (in xy), clipped to the tube's 40-gon (in yz).
    const Polygon2 section = regularPolygon(40, 10.0, RadiusKind::Circumscribed);
    PartBuilder body("tube-with-rod");
    for (const auto& w : decomposePlate(rectangle(Vec2(-halfLength, -10.5), Vec2(halfLength, 10.5)), {bore})) {
        Polytope p = clipToYzPolygon(Polytope::prism(w, -10.5, 10.5), section);
        if (!p.empty()) body.add(p);
    }

    PartBuilder pin("pin");
    pin.add(cylinder(boreSegments, 2.5, RadiusKind::Inscribed, -20.0, 20.0));

    Scenario s;
    s.scene = makeScene("cross-pin", {pin.build(), body.build()}, c);
    s.passageLength = 30.0;
    s.referencePath = {Vec3::Zero(), Vec3(0, 0, 31.0)};
    return s;
}

}  // namespace unbolt::assets::detail
