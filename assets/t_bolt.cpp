// t-bolt: a T-bolt slid along the undercut channel of a T-slot rail to its open end.
#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

Scenario makeTBolt(double c) {
    // Rail along y from -50 to 50, 40 wide. Channel 20 + (8/3) c wide (20.4 at c = 0.15), 6 + 2c high
    // (z from 0); slot opening 8 + 2c between lips 8 thick; 6 mm base under the channel.
    const double wc = 10.0 + (4.0 / 3.0) * c;  // half channel width
    const double wo = 4.0 + c;                 // half opening
    const double hc = 6.0 + 2.0 * c;           // channel height
    const double top = hc + 8.0;
    PartBuilder rail("rail");
    rail.add(Polytope::box(Vec3(-20, -50, -6), Vec3(20, 50, 0)));
    rail.add(Polytope::box(Vec3(-20, -50, 0), Vec3(-wc, 50, hc)));
    rail.add(Polytope::box(Vec3(wc, -50, 0), Vec3(20, 50, hc)));
    rail.add(Polytope::box(Vec3(-20, -50, hc), Vec3(-wo, 50, top)));
    rail.add(Polytope::box(Vec3(wo, -50, hc), Vec3(20, 50, top)));
    PartBuilder cap("end-cap");
    cap.add(Polytope::box(Vec3(-20, -55, -6), Vec3(20, -50, top)));

    // Moving: head 20 (across) x 10 (along) x 6, centred in the channel; shank 8 x 25 up through the slot.
    PartBuilder bolt("t-bolt");
    bolt.add(Polytope::box(Vec3(-10, -5, c), Vec3(10, 5, c + 6.0)));
    bolt.add(cylinder(32, 4.0, RadiusKind::Inscribed, c + 6.0, c + 31.0));

    Scenario s;
    s.scene = makeScene("t-bolt", {bolt.build(), rail.build(), cap.build()}, c);
    s.passageLength = 55.0;  // head (10 long) from y = 0 to past the open end at y = 50
    s.referencePath = {Vec3::Zero(), Vec3(0, 56.0, 0)};
    return s;
}

}  // namespace unbolt::assets::detail
