// The trap: a rod in a closed shell whose one exit is a narrow funnel.
//
// A square rod (3 x 3 x 20) lies in a closed side pocket of a 24 mm cubic chamber, c around it. The chamber's
// only exit is a funnel in its ceiling, narrowing from 16 to 3 + 2c over 8 mm, then a 2 mm throat. The rod cannot
// stand up in the pocket nor leave it but lengthwise; in the chamber it can turn upright only once lifted clear
// of the floor (it is 20 long, the chamber 24 high); upright and centred it rises through the funnel.
#include <cmath>

#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

Scenario makeTrapPuzzle(double c) {
    const double s = 1.5, rodLength = 20.0;        // rod half-section, length
    const double half = 12.0, height = 24.0, wall = 3.0;  // chamber interior x, y in [-12, 12], z in [0, 24]
    const double pocket0 = half, pocket1 = half + rodLength + 1.0 + c;  // pocket interior along x
    const double a = s + c;                        // half width of the pocket, the throat
    const double funnel0 = height, funnel1 = height + 8.0, mouth = 8.0, top = funnel1 + 2.0;
    const double out = half + wall;

    PartBuilder shell("trap");
    shell.add(Polytope::box(Vec3(-out, -out, -wall), Vec3(out, out, 0)));               // floor
    shell.add(Polytope::box(Vec3(-out, -out, 0), Vec3(-half, out, height)));            // -x wall
    shell.add(Polytope::box(Vec3(-half, half, 0), Vec3(half, out, height)));            // +y wall
    shell.add(Polytope::box(Vec3(-half, -out, 0), Vec3(half, -half, height)));          // -y wall
    shell.add(Polytope::box(Vec3(half, -out, 0), Vec3(out, -a, height)));               // +x wall, round the pocket
    shell.add(Polytope::box(Vec3(half, a, 0), Vec3(out, out, height)));
    shell.add(Polytope::box(Vec3(half, -a, 2 * a), Vec3(out, a, height)));
    // The pocket: floor, ceiling, sides and end cap, out to pocket1 + wall.
    const double end = pocket1 + wall;
    shell.add(Polytope::box(Vec3(out, -a - wall, -wall), Vec3(end, a + wall, 0)));
    shell.add(Polytope::box(Vec3(out, -a - wall, 2 * a), Vec3(end, a + wall, 2 * a + wall)));
    shell.add(Polytope::box(Vec3(out, a, 0), Vec3(end, a + wall, 2 * a)));
    shell.add(Polytope::box(Vec3(out, -a - wall, 0), Vec3(end, -a, 2 * a)));
    shell.add(Polytope::box(Vec3(pocket1, -a, 0), Vec3(end, a, 2 * a)));
    // The funnel: four pieces, each between the block's side and the frustum's face (half width mouth at funnel0
    // to a at funnel1), cut by the diagonals.
    const double slope = (a - mouth) / (funnel1 - funnel0);  // the face: x = mouth + slope (z - funnel0)
    const Polytope side = Polytope::box(Vec3(-out, -out, funnel0), Vec3(out, out, funnel1))
                              .clipped(Vec3(-1, 0, slope), -mouth + slope * funnel0)
                              .clipped(Vec3(-1, 1, 0), 0.0)
                              .clipped(Vec3(-1, -1, 0), 0.0);
    for (int k = 0; k < 4; ++k) shell.add(side, rotation(Vec3::UnitZ(), 0.5 * kPi * k));
    // The throat: a square hole of half width a.
    shell.add(Polytope::box(Vec3(-out, -out, funnel1), Vec3(-a, out, top)));
    shell.add(Polytope::box(Vec3(a, -out, funnel1), Vec3(out, out, top)));
    shell.add(Polytope::box(Vec3(-a, -out, funnel1), Vec3(a, -a, top)));
    shell.add(Polytope::box(Vec3(-a, a, funnel1), Vec3(a, out, top)));

    // The rod along x in the pocket, 1 mm from the chamber.
    PartBuilder rod("rod");
    rod.add(Polytope::box(Vec3(pocket0 + 1.0, -s, c), Vec3(pocket0 + 1.0 + rodLength, s, c + 2 * s)));

    Scenario sc = rotationScenario("trap", {rod.build(), shell.build()}, c, rodLength + 1.0);
    const Vec3 mid(pocket0 + 1.0 + 0.5 * rodLength, 0, c + s), y = Vec3::UnitY();
    const Vec3 centred(0, 0, c + s), lifted(0, 0, 0.5 * height);
    auto at = [&](double angle, const Vec3& where) { return turnedAbout(*sc.scene, y, angle, mid, where); };
    sc.referencePoses = {Pose{},
                         at(0.0, centred),
                         at(0.0, lifted),
                         at(-0.25 * kPi, lifted),
                         at(-0.5 * kPi, lifted),
                         at(-0.5 * kPi, Vec3(0, 0, top + 0.5 * rodLength + 2.0))};
    return sc;
}

}  // namespace unbolt::assets::detail
