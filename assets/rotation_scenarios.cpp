// The scenarios that need rotation: bayonet, nut-bolt, key-lock, l-bracket.
//
// In each, the moving part is captive under any translation (a lug in a notch, a thread, a turned key
// blade, a foot longer than the slot) and the reference path turns it: push-turn-pull, a 4-turn screw,
// turn-pull, lower-tilt-lift. The round parts are polygons on common rays (every piece a prism of a
// quadrilateral between two rays), sized so that a turn by ANY angle keeps the stated gap: a part's
// outermost vertices lie on a circle whose radius is the mating hole's apothem minus c, and its inner
// surfaces' apothem is the mating peg's vertex radius plus c. Poses follow Scene.h (rotation about the
// moving part's rotation centre, Scene::rotationCenter); turnedAbout() converts "turn about this point of the part".
#include <cmath>
#include <limits>

#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

namespace {

double deg(double d) { return d * kPi / 180.0; }

Vec2 polar(double r, double a) { return r * Vec2(std::cos(a), std::sin(a)); }

/// The prism over the quadrilateral between rays a0 < a1 (a1 - a0 < pi) from radius rIn to rOut.
Polytope sector(double a0, double a1, double rIn, double rOut, double z0, double z1) {
    return Polytope::prism({polar(rIn, a0), polar(rOut, a0), polar(rOut, a1), polar(rIn, a1)}, z0, z1);
}

}  // namespace

Scenario makeBayonet(double c) {
    // Axis z, 36 rays every 10 deg. Plug: 36-gon of vertex radius 8 (z 0..30); two lugs (radius 7.5..11,
    // 4 high, z 8..12 at the start) at 40 and 220 deg, each resting in a notch. The socket's J-slot per lug:
    // axial channel over [-10, 10] deg from the groove to the top, groove over [-10, 50] deg 2 mm below the
    // start, notch over [30, 50] deg. Out: push 2 down, turn -40 deg, pull 24 up.
    const int n = 36;
    const double step = 2.0 * kPi / n;
    const double r = 8.0, rLug = 11.0, rOut = 16.0, push = 2.0, hLug = 4.0, zLug = 8.0;
    const double rBore = (r + c) / std::cos(0.5 * step), rSlot = (rLug + c) / std::cos(0.5 * step);
    // Lug sides on rays delta inside the slot's: the slot side starts at radius rBore, so the gap is c.
    const double halfLug = deg(10.0) - std::asin(c / rBore);
    const double zFloor = -push - 1.0, zGroove0 = zLug - push - c, zGroove1 = zLug - push + hLug + c;
    const double zNotch1 = zLug + hLug + c, zTop = zNotch1 + 6.0;

    PartBuilder socket("socket");
    socket.add(cylinder(n, rOut, RadiusKind::Circumscribed, zFloor - 4.0, zFloor, 0.5 * step));
    for (int k = 0; k < n; ++k) {
        // Mid angle of ray interval k, folded onto one lug's half turn, in degrees [0, 180).
        const double mid = std::fmod((k + 0.5) * 10.0, 180.0);
        const bool channel = mid < 10.0 || mid > 170.0, notch = mid > 30.0 && mid < 50.0;
        const bool groove = mid < 50.0 || mid > 170.0;
        // (z0, z1, inner radius) per layer, merged when equal.
        const double layers[4][3] = {{zFloor, zGroove0, rBore},
                                     {zGroove0, zGroove1, groove ? rSlot : rBore},
                                     {zGroove1, zNotch1, channel || notch ? rSlot : rBore},
                                     {zNotch1, zTop, channel ? rSlot : rBore}};
        double z0 = layers[0][0], rIn = layers[0][2];
        for (int i = 1; i <= 4; ++i) {
            if (i < 4 && layers[i][2] == rIn) continue;
            socket.add(sector(k * step, (k + 1) * step, rIn, rOut, z0, layers[i - 1][1]));
            if (i < 4) z0 = layers[i][0], rIn = layers[i][2];
        }
    }
    PartBuilder plug("bayonet-plug");
    plug.add(cylinder(n, r, RadiusKind::Circumscribed, 0.0, 30.0, 0.5 * step));
    for (double a : {deg(40.0), deg(220.0)}) plug.add(sector(a - halfLug, a + halfLug, 7.5, rLug, zLug, zLug + hLug));

    Scenario s = rotationScenario("bayonet", {plug.build(), socket.build()}, c, push + hLug + 6.0);
    const Scene& sc = *s.scene;
    const Vec3 z = Vec3::UnitZ(), o = Vec3::Zero(), down(0, 0, -push);
    s.referencePoses = {Pose{}, turnedAbout(sc, z, 0.0, o, down), turnedAbout(sc, z, deg(-20.0), o, down),
                        turnedAbout(sc, z, deg(-40.0), o, down), turnedAbout(sc, z, deg(-40.0), o, down + Vec3(0, 0, 24.0))};
    return s;
}

Scenario makeNutBolt(double c) {
    // Axis z, 12 rays every 30 deg, pitch 3: the thread is a staircase of 12 steps of h = 0.25 a turn.
    // Bolt: core of vertex radius 8, ridges 1 thick out to radius 10 at z = 0.3 + k h + j p. Nut (z 0..10.5):
    // 12 body pieces from the apothem 10 + c out to radius 15, ridges between the bolt's with axial play
    // e = h + c each side (a screw by one step must clear the next step), inner apothem 8 + c. Unscrewing
    // is a turn of +phi with a rise of p phi / 2 pi: four turns lift the nut off the bolt (top 11.5).
    const int n = 12;
    const double step = 2.0 * kPi / n, pitch = 3.0, h = pitch / n, w = 1.0, e = h + c, a0 = 0.3;
    const double rCore = 8.0, rMajor = 10.0, rOut = 15.0, height = 10.5, zBolt0 = -3.0, zBoltTop = height + 1.0;
    const double rNutIn = (rCore + c) / std::cos(0.5 * step), rNutBody = (rMajor + c) / std::cos(0.5 * step);
    const double minHeight = 0.4;  // clipped ridge steps thinner than this are left out (thin pieces)

    PartBuilder nut("nut");
    PartBuilder bolt("bolt");
    bolt.add(Polytope::box(Vec3(-20, -20, -8.0), Vec3(20, 20, zBolt0)));
    bolt.add(cylinder(n, rCore, RadiusKind::Circumscribed, -8.0, zBoltTop, 0.0));  // vertices mid-interval
    for (int k = 0; k < n; ++k) {
        const double b0 = k * step, b1 = (k + 1) * step;
        nut.add(sector(b0, b1, rNutBody, rOut, 0.0, height));
        for (int j = -2; j <= 5; ++j) {
            const double base = a0 + k * h + j * pitch;
            const double ridge0 = std::max(base, zBolt0), ridge1 = std::min(base + w, zBoltTop);
            if (ridge1 - ridge0 >= minHeight) bolt.add(sector(b0, b1, rCore - 0.5, rMajor, ridge0, ridge1));
            const double nut0 = std::max(base + w + e, 0.0), nut1 = std::min(base + pitch - e, height);
            if (nut1 - nut0 >= minHeight) nut.add(sector(b0, b1, rNutIn, rNutBody + 0.5, nut0, nut1));
        }
    }
    Scenario s = rotationScenario("nut-bolt", {nut.build(), bolt.build()}, c, height);
    const int turns = 4, perTurn = 12;
    for (int i = 0; i <= turns * perTurn; ++i) {
        const double phi = 2.0 * kPi * i / perTurn;
        s.referencePoses.push_back(
            turnedAbout(*s.scene, Vec3::UnitZ(), phi, Vec3::Zero(), Vec3(0, 0, pitch * phi / (2.0 * kPi))));
    }
    return s;
}

Scenario makeKeyLock(double c) {
    // Axis z. Face plate (24 x 24, z 0..4) with a keyway 8 + 2c along x by 2.4 + 2c along y; behind it a
    // round chamber (apothem 5.3, z -12..0) and a back plate. The key's blade (8 x 2.4 x 9.5) is turned
    // 90 deg in the chamber (its 8 mm along y); its shank (16-gon, vertex radius 1.2, a vertex on +y: gap c
    // to the keyway) passes the plate; the bow is outside. Out: turn 90 deg, pull 16 up.
    const double halfSlotX = 4.0 + c, halfSlotY = 1.2 + c;
    PartBuilder lock("lock");
    lock.add(Polytope::box(Vec3(-12, -12, 0), Vec3(-halfSlotX, 12, 4)));
    lock.add(Polytope::box(Vec3(halfSlotX, -12, 0), Vec3(12, 12, 4)));
    lock.add(Polytope::box(Vec3(-halfSlotX, -12, 0), Vec3(halfSlotX, -halfSlotY, 4)));
    lock.add(Polytope::box(Vec3(-halfSlotX, halfSlotY, 0), Vec3(halfSlotX, 12, 4)));
    lock.add(tube(24, 5.3, 11.9, RadiusKind::Circumscribed, -12.0, 0.0));
    lock.add(Polytope::box(Vec3(-12, -12, -15), Vec3(12, 12, -12)));

    PartBuilder key("key");
    key.add(Polytope::box(Vec3(-1.2, -4, -10), Vec3(1.2, 4, -0.5)));
    key.add(cylinder(16, 1.2, RadiusKind::Circumscribed, -1.0, 7.0, deg(11.25)));
    key.add(Polytope::box(Vec3(-1.5, -8, 7), Vec3(1.5, 8, 10)));

    Scenario s = rotationScenario("key-lock", {key.build(), lock.build()}, c, 4.0);
    const Vec3 z = Vec3::UnitZ(), o = Vec3::Zero();
    s.referencePoses = {Pose{}, turnedAbout(*s.scene, z, deg(45.0), o, o), turnedAbout(*s.scene, z, deg(90.0), o, o),
                        turnedAbout(*s.scene, z, deg(90.0), o, Vec3(0, 0, 16.0))};
    return s;
}

Scenario makeLBracket(double c) {
    // An L in the yz-plane, 3 thick along x: foot y 0..24 (4 high) hooked c under a plate (z 0..3), leg
    // y 0..4 up through the plate's slot (3 + 2c along x). Lowered 3 and tilted -45 deg about x through the
    // leg's point at mid-plate, its shadow along z is 19.8 wide (the foot is 24): the slot is exactly that
    // shadow plus c each side, so the lift keeps the gap c. A closed box below the plate holds the foot.
    const double t = 3.0, lower = 3.0, tilt = deg(-45.0);
    const Vec3 foot0(-0.5 * t, 0, -c - 4.0), foot1(0.5 * t, 24, -c), leg0(-0.5 * t, 0, -c), leg1(0.5 * t, 4, 20);
    const Vec3 pivot(0, 2, 1.5), q = pivot + Vec3(0, 0, lower);  // world point of the turn, the part's point there
    const Eigen::AngleAxisd turn(tilt, Vec3::UnitX());
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, bottom = lo;
    for (const auto& [a, b] : {std::pair{foot0, foot1}, std::pair{leg0, leg1}})
        for (int i = 0; i < 8; ++i) {
            const Vec3 v((i & 1) ? b.x() : a.x(), (i & 2) ? b.y() : a.y(), (i & 4) ? b.z() : a.z());
            const Vec3 m = turn * (v - q) + pivot;
            lo = std::min(lo, m.y()), hi = std::max(hi, m.y()), bottom = std::min(bottom, m.z());
        }
    const double slotLo = lo - c, slotHi = hi + c, halfX = 0.5 * t + c;
    PartBuilder frame("slotted-box");
    frame.add(Polytope::box(Vec3(-6, -10, 0), Vec3(-halfX, 30, 3)));
    frame.add(Polytope::box(Vec3(halfX, -10, 0), Vec3(6, 30, 3)));
    frame.add(Polytope::box(Vec3(-halfX, -10, 0), Vec3(halfX, slotLo, 3)));
    frame.add(Polytope::box(Vec3(-halfX, slotHi, 0), Vec3(halfX, 30, 3)));
    frame.add(Polytope::box(Vec3(-9, -13, -30), Vec3(9, 33, -26)));
    frame.add(Polytope::box(Vec3(-9, -13, -26), Vec3(-6, 33, 3)));
    frame.add(Polytope::box(Vec3(6, -13, -26), Vec3(9, 33, 3)));
    frame.add(Polytope::box(Vec3(-6, -13, -26), Vec3(6, -10, 3)));
    frame.add(Polytope::box(Vec3(-6, 30, -26), Vec3(6, 33, 3)));

    PartBuilder bracket("l-bracket");
    bracket.add(Polytope::box(foot0, foot1));
    bracket.add(Polytope::box(leg0, leg1));

    Scenario s = rotationScenario("l-bracket", {bracket.build(), frame.build()}, c, 3.0);
    const Scene& sc = *s.scene;
    const Vec3 x = Vec3::UnitX(), lift(0, 0, 3.0 - bottom + 1.0);
    s.referencePoses = {Pose{}, turnedAbout(sc, x, 0.0, q, pivot), turnedAbout(sc, x, 0.5 * tilt, q, pivot),
                        turnedAbout(sc, x, tilt, q, pivot), turnedAbout(sc, x, tilt, q, pivot + lift)};
    return s;
}

}  // namespace unbolt::assets::detail
