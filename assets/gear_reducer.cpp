// gear-reducer: a spur gear slid off a keyed shaft, in mesh with a fixed gear, inside an open-top housing.
#include <algorithm>
#include <cmath>

#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

namespace {

constexpr int kTeeth = 20;
constexpr double kModule = 2.0;
constexpr double kPressureAngle = 20.0 * kPi / 180.0;

double involute(double a) { return std::tan(a) - a; }

/// One tooth centred on angle `theta`: involute flanks (sampled; the hull of the samples lies inside the
/// true tooth, so the backlash is at least the nominal one), radial below the base circle, buried
/// 0.5 mm into the hub.
Polygon2 tooth(double theta, double backlash) {
    const double rp = 0.5 * kModule * kTeeth, rb = rp * std::cos(kPressureAngle);
    const double ra = rp + kModule, rf = rp - 1.25 * kModule;
    const double s = 0.5 * kPi * kModule - 0.5 * backlash;  // tooth thickness at the pitch circle
    const double psiBase = s / (2.0 * rp) + involute(kPressureAngle);
    std::vector<Vec2> pts;
    auto add = [&](double r, double psi) {
        pts.push_back(r * Vec2(std::cos(theta + psi), std::sin(theta + psi)));
        pts.push_back(r * Vec2(std::cos(theta - psi), std::sin(theta - psi)));
    };
    add(rf - 0.5, psiBase);
    add(rb, psiBase);
    const int samples = 6;
    for (int i = 1; i <= samples; ++i) {
        const double r = rb + (ra - rb) * i / samples;
        add(r, psiBase - involute(std::acos(rb / r)));
    }
    return convexHull(pts);
}

/// Hub (root circle minus bore, optionally minus a keyway on +y) and teeth, z from z0 to z1.
std::vector<Polytope> gear(double toothPhase, double backlash, const Hole& bore, const Polygon2* keyway, double z0,
                           double z1) {
    const double rf = 0.5 * kModule * kTeeth - 1.25 * kModule;
    std::vector<Polytope> out;
    for (const auto& w : decomposePlate(regularPolygon(60, rf, RadiusKind::Circumscribed), {bore})) {
        if (keyway) {
            for (const auto& part : subtract(w, *keyway)) out.push_back(Polytope::prism(part, z0, z1));
        } else {
            out.push_back(Polytope::prism(w, z0, z1));
        }
    }
    for (int k = 0; k < kTeeth; ++k) out.push_back(Polytope::prism(tooth(toothPhase + 2.0 * kPi * k / kTeeth, backlash), z0, z1));
    return out;
}

}  // namespace

Scenario makeGearReducer(double c) {
    // Circular backlash at the pitch circle, split over both gears: 0.2 mm as specified; for key
    // clearances above 0.05 it grows as 4 c, so the key (normal tooth gap ~ backlash / 2 cos 20 deg =
    // 1.9 c) stays the narrowest passage.
    const double backlash = std::max(0.2, 4.0 * c);
    // Shaft 12 with a 4 x 4 key (DIN 6885: 2.5 deep in the shaft) over z 12..42; shaft z 0..45.
    // Hub keyway 4 + 2c wide, 1.8 deep from the bore surface (0.3 radial clearance over the key).
    const double zg0 = 24.0, zg1 = 36.0;
    PartBuilder shaft("keyed-shaft");
    shaft.add(cylinder(32, 6.0, RadiusKind::Inscribed, 0.0, 45.0));
    shaft.add(Polytope::box(Vec3(-2.0, 3.5, 12.0), Vec3(2.0, 7.5, 42.0)));

    const Polygon2 keyway = rectangle(Vec2(-2.0 - c, 0.0), Vec2(2.0 + c, 7.5 + std::max(0.3, 2.0 * c)));
    PartBuilder moving("gear");
    moving.add(gear(0.0, backlash, roundHole(Vec2::Zero(), 6.0 + c, 32), &keyway, zg0, zg1));

    // Second gear at centre distance 40 on +x, turned half a pitch so its teeth straddle ours.
    PartBuilder gear2("fixed-gear");
    gear2.add(gear(kPi / kTeeth, backlash, roundHole(Vec2::Zero(), 6.0, 32), nullptr, zg0, zg1), translation(Vec3(40, 0, 0)));
    gear2.add(cylinder(32, 6.0, RadiusKind::Inscribed, 0.0, 45.0), translation(Vec3(40, 0, 0)));

    // Open-top housing: floor 100 x 60 x 6, walls 6 thick up to z = 40.
    PartBuilder housing("housing");
    housing.add(Polytope::box(Vec3(-30, -30, -6), Vec3(70, 30, 0)));
    housing.add(Polytope::box(Vec3(-30, -30, 0), Vec3(-24, 30, 40)));
    housing.add(Polytope::box(Vec3(64, -30, 0), Vec3(70, 30, 40)));
    housing.add(Polytope::box(Vec3(-24, -30, 0), Vec3(64, -24, 40)));
    housing.add(Polytope::box(Vec3(-24, 24, 0), Vec3(64, 30, 40)));

    Scenario s;
    s.scene = makeScene("gear-reducer", {moving.build(), shaft.build(), gear2.build(), housing.build()}, c);
    s.passageLength = 42.0 - zg0;  // along the key
    s.referencePath = {Vec3::Zero(), Vec3(0, 0, 45.0 - zg0 + 1.0)};
    return s;
}

}  // namespace unbolt::assets::detail
