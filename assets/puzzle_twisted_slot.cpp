// The twisted slot: a flat plate through a slot whose section turns along its length.
//
// The plate (10 x 2, 3 long along the slot's axis z) is rigid, so a slot that fits it everywhere along a helical
// path must be wider than its section at any one height: layer by layer (3 mm each), the slot's hole is the union
// of the plate's section (grown by c) over every angle the plate takes while any of it is in the layer. That
// union is exact: the two extreme rectangles, and the arcs their corners sweep (circumscribed, so nothing of the
// union is cut off). The angle along the axis is straight, a right-hand helix, straight, a left-hand helix,
// straight; so no single helix, turn or pull gets the plate out, and the reference path is the helix itself
// (OMPL's SE(3) interpolation about a fixed axis with linear translation is exactly a helix).
#include <algorithm>
#include <cmath>
#include <limits>

#include "assets/detail/Builtin.h"

namespace unbolt::assets::detail {

namespace {

double deg(double d) { return d * kPi / 180.0; }

Vec2 polar(double r, double a) { return r * Vec2(std::cos(a), std::sin(a)); }

Polygon2 rotatedRect(double halfW, double halfT, double a) {
    const Eigen::Rotation2Dd R(a);
    return {R * Vec2(halfW, halfT), R * Vec2(-halfW, halfT), R * Vec2(-halfW, -halfT), R * Vec2(halfW, -halfT)};
}

/// Distance from the origin to the boundary of a convex polygon around it, along angle phi.
double radial(const Polygon2& poly, double phi) {
    const Vec2 u(std::cos(phi), std::sin(phi));
    double r = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2 p = poly[i], e = poly[(i + 1) % poly.size()] - p;
        const Vec2 n = Vec2(e.y(), -e.x()).normalized();  // outward (counter-clockwise polygon)
        const double rate = n.dot(u);
        if (rate > 1e-12) r = std::min(r, n.dot(p) / rate);
    }
    return r;
}

double wrap(double a, double period) { return a - period * std::floor(a / period); }

/// Angle of the crossing of segments p0p1 and q0q1, if they cross.
void addCrossing(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1, std::vector<double>& angles) {
    const Vec2 r = p1 - p0, s = q1 - q0;
    const double den = r.x() * s.y() - r.y() * s.x();
    if (std::abs(den) < 1e-14) return;
    const Vec2 w = q0 - p0;
    const double t = (w.x() * s.y() - w.y() * s.x()) / den, u = (w.x() * r.y() - w.y() * r.x()) / den;
    if (t < 0 || t > 1 || u < 0 || u > 1) return;
    const Vec2 x = p0 + t * r;
    angles.push_back(std::atan2(x.y(), x.x()));
}

/// The union of the rectangle (half sizes halfW along its long axis, halfT) turned by every angle in [a, b]
/// (b - a < pi / 2), as a polygon star-shaped about the origin that contains it: outside the arcs swept by the
/// corners the union's boundary is the outer of the two extreme rectangles (the rectangle's radial extent has its
/// maxima at the corners), on the arcs the circumscribed polygon of the corner circle (steps of at most maxStep).
Polygon2 sweptRectangle(double halfW, double halfT, double a, double b, double maxStep) {
    if (b - a < 1e-12) return rotatedRect(halfW, halfT, a);
    const Polygon2 ra = rotatedRect(halfW, halfT, a), rb = rotatedRect(halfW, halfT, b);
    const double psi = std::atan2(halfT, halfW), rho = std::hypot(halfW, halfT);
    // Corner directions sweep [a + psi, b + psi] and [a - psi, b - psi] (and the same plus pi).
    auto onArc = [&](double phi) {
        for (double base : {a + psi, a - psi})
            if (wrap(phi - base + 1e-12, kPi) <= b - a + 2e-12) return true;
        return false;
    };
    std::vector<double> angles;
    for (double base : {a + psi, a - psi, b + psi, b - psi}) angles.insert(angles.end(), {base, base + kPi});
    for (const auto* r : {&ra, &rb})
        for (const auto& v : *r) angles.push_back(std::atan2(v.y(), v.x()));
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) addCrossing(ra[i], ra[(i + 1) % 4], rb[j], rb[(j + 1) % 4], angles);
    const std::size_t arcEnds = 8;  // inside an arc only its own subdivision counts
    for (std::size_t i = 0; i < angles.size(); ++i) {
        const double eps = 1e-9;
        if (i >= arcEnds && onArc(angles[i] - eps) && onArc(angles[i] + eps)) angles[i] = angles[0];
        angles[i] = wrap(angles[i], 2.0 * kPi);
    }
    std::sort(angles.begin(), angles.end());
    std::vector<double> critical;
    for (double x : angles)
        if (critical.empty() || x - critical.back() > 1e-9) critical.push_back(x);
    if (critical.size() > 1 && critical.front() + 2.0 * kPi - critical.back() < 1e-9) critical.pop_back();

    auto envelope = [&](double phi) { return onArc(phi) ? rho : std::max(radial(ra, phi), radial(rb, phi)); };
    Polygon2 out;
    for (std::size_t k = 0; k < critical.size(); ++k) {
        const double p0 = critical[k], p1 = k + 1 < critical.size() ? critical[k + 1] : critical[0] + 2.0 * kPi;
        out.push_back(polar(envelope(p0), p0));
        if (!onArc(0.5 * (p0 + p1))) continue;  // one straight edge of one extreme rectangle
        const int n = std::max(1, static_cast<int>(std::ceil((p1 - p0) / maxStep)));
        const double step = (p1 - p0) / n;
        for (int j = 0; j < n; ++j) out.push_back(polar(rho / std::cos(0.5 * step), p0 + (j + 0.5) * step));
    }
    return out;
}

/// The plate's angle when its centre is at height z: piecewise linear through the knots (z, angle), constant
/// beyond them.
double angleAt(const std::vector<std::pair<double, double>>& knots, double z) {
    if (z <= knots.front().first) return knots.front().second;
    for (std::size_t i = 0; i + 1 < knots.size(); ++i)
        if (z <= knots[i + 1].first) {
            const double s = (z - knots[i].first) / (knots[i + 1].first - knots[i].first);
            return knots[i].second + s * (knots[i + 1].second - knots[i].second);
        }
    return knots.back().second;
}

}  // namespace

Scenario makeTwistedSlot(double c) {
    // Plate x in [-5, 5], y in [-1, 1], z in [0, 3] (centre at z 1.5). Slot layers of 3 mm from the floor
    // (z = -c) to z = 42 in a 16-gon block of radius 12. The plate's angle at centre height z: 0 up to 7.5,
    // +60 deg by 19.5, held to 23.5, -30 deg by 35.5, held. The first two layers are exact rectangles (the
    // plate starts captive: it can neither turn nor leave sideways; c <= 1.5).
    const double halfW = 5.0, halfT = 1.0, length = 3.0, layer = 3.0, top = 42.0, rOut = 12.0;
    const std::vector<std::pair<double, double>> knots = {
        {7.5, 0.0}, {19.5, deg(60.0)}, {23.5, deg(60.0)}, {35.5, deg(-30.0)}};
    const Polygon2 outer = regularPolygon(16, rOut, RadiusKind::Circumscribed);

    PartBuilder block("twisted-slot");
    block.add(cylinder(16, rOut, RadiusKind::Circumscribed, -c - 3.0, -c));
    for (double z0 = -c; z0 < top - 1e-9;) {
        const double z1 = z0 < 0.0 ? layer : z0 + layer;  // the first layer starts at the floor
        // Every angle the plate takes while any of it is within c of [z0, z1] (centre heights [z0 - l/2 - c,
        // z1 + l/2 + c]: so the plate, turning past a layer's edge, clears it by c, not c / sqrt(1 + slope^2)).
        // The angle is piecewise linear: its extremes over the range sit at the range's ends or at knots.
        const double from = z0 - 0.5 * length - c, to = z1 + 0.5 * length + c;
        double lo = std::min(angleAt(knots, from), angleAt(knots, to)), hi = std::max(angleAt(knots, from), angleAt(knots, to));
        for (const auto& [kz, ka] : knots)
            if (kz >= from && kz <= to) lo = std::min(lo, ka), hi = std::max(hi, ka);
        // A sliver of a turn would give sliver pieces: a range under 2 deg is widened to 2 deg (more room).
        if (hi > lo && hi - lo < deg(2.0)) {
            const double mid = 0.5 * (lo + hi);
            lo = mid - deg(1.0), hi = mid + deg(1.0);
        }
        Hole hole;
        hole.boundary = sweptRectangle(halfW + c, halfT + c, lo, hi, deg(10.0));
        block.add(plateWithHoles(outer, {hole}, z0, z1));
        z0 = z1;
    }
    PartBuilder plate("flat-plate");
    plate.add(Polytope::box(Vec3(-halfW, -halfT, 0.0), Vec3(halfW, halfT, length)));

    Scenario s = rotationScenario("twisted-slot", {plate.build(), block.build()}, c, top);
    const Vec3 centre(0, 0, 0.5 * length), z = Vec3::UnitZ();
    auto at = [&](double height, double angle) { return turnedAbout(*s.scene, z, angle, centre, Vec3(0, 0, height)); };
    s.referencePoses = {Pose{}};
    for (const auto& [kz, ka] : knots) s.referencePoses.push_back(at(kz, ka));
    s.referencePoses.push_back(at(top + length + 2.0, knots.back().second));
    return s;
}

}  // namespace unbolt::assets::detail
