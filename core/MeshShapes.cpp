#include "core/MeshShapes.h"

#include <cmath>

namespace unbolt {

Mesh prismMesh(double radius, double z0, double z1, int segments) {
    Mesh m;
    for (int i = 0; i < segments; ++i) {
        const double a = 2 * M_PI * i / segments;
        m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z0);
        m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z1);
    }
    const int c0 = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(0, 0, z0);
    m.vertices.emplace_back(0, 0, z1);
    for (int i = 0; i < segments; ++i) {
        const int j = (i + 1) % segments;
        const int a0 = 2 * i, a1 = 2 * i + 1, b0 = 2 * j, b1 = 2 * j + 1;
        m.triangles.push_back({a0, b0, b1});
        m.triangles.push_back({a0, b1, a1});
        m.triangles.push_back({c0, b0, a0});
        m.triangles.push_back({c0 + 1, a1, b1});
    }
    return m;
}

namespace {

/// Side wall through the closed polygon `ring` (counter-clockwise seen from +z), from z=0 to z=length in
/// `rings` bands; vertex (i, k) is base + i (rings + 1) + k. `outward`: faces away from the axis.
void addWall(Mesh& m, const std::vector<Eigen::Vector2d>& ring, double length, int rings, bool outward) {
    const int base = static_cast<int>(m.vertices.size());
    const int n = static_cast<int>(ring.size());
    for (const auto& p : ring)
        for (int k = 0; k <= rings; ++k) m.vertices.emplace_back(p.x(), p.y(), length * k / rings);
    auto at = [&](int i, int k) { return base + (i % n) * (rings + 1) + k; };
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < rings; ++k) {
            const int a = at(i, k), b = at(i + 1, k), c = at(i + 1, k + 1), d = at(i, k + 1);
            if (outward) {
                m.triangles.push_back({a, b, c});
                m.triangles.push_back({a, c, d});
            } else {
                m.triangles.push_back({a, c, b});
                m.triangles.push_back({a, d, c});
            }
        }
}

std::vector<Eigen::Vector2d> polygon(double circumradius, int segments) {
    std::vector<Eigen::Vector2d> out;
    for (int i = 0; i < segments; ++i) {
        const double a = 2 * M_PI * i / segments;
        out.emplace_back(circumradius * std::cos(a), circumradius * std::sin(a));
    }
    return out;
}

/// Index of the wall vertex of polygon point i at band k (see addWall).
int wallVertex(int base, int i, int k, int n, int rings) { return base + (i % n) * (rings + 1) + k; }

}  // namespace

Mesh pipeMesh(double innerRadius, double outerRadius, double length, int segments, int rings) {
    Mesh m;
    const auto outer = polygon(outerRadius, segments);
    const auto inner = polygon(innerRadius / std::cos(M_PI / segments), segments);
    addWall(m, outer, length, rings, true);
    const int innerBase = static_cast<int>(m.vertices.size());
    addWall(m, inner, length, rings, false);
    // End annuli between the walls' first and last rows.
    for (int i = 0; i < segments; ++i) {
        const int ob = wallVertex(0, i, 0, segments, rings), ob2 = wallVertex(0, i + 1, 0, segments, rings);
        const int ib = wallVertex(innerBase, i, 0, segments, rings), ib2 = wallVertex(innerBase, i + 1, 0, segments, rings);
        m.triangles.push_back({ob, ib2, ob2});  // bottom, facing -z
        m.triangles.push_back({ob, ib, ib2});
        const int ot = ob + rings, ot2 = ob2 + rings, it = ib + rings, it2 = ib2 + rings;
        m.triangles.push_back({ot, ot2, it2});  // top, facing +z
        m.triangles.push_back({ot, it2, it});
    }
    return m;
}

Mesh gearMesh(double rootRadius, double tipRadius, double thickness, int teeth, int arcPoints, int rings) {
    // Profile: per tooth a root arc, a rising flank, a tip arc and a falling flank (each arcPoints segments).
    std::vector<Eigen::Vector2d> profile;
    const double pitch = 2 * M_PI / teeth;
    for (int t = 0; t < teeth; ++t) {
        const double a0 = t * pitch;
        auto polar = [](double r, double a) { return Eigen::Vector2d(r * std::cos(a), r * std::sin(a)); };
        for (int k = 0; k < arcPoints; ++k) profile.push_back(polar(rootRadius, a0 + 0.4 * pitch * k / arcPoints));
        for (int k = 0; k < arcPoints; ++k) {
            const double f = static_cast<double>(k) / arcPoints;
            profile.push_back(polar(rootRadius + f * (tipRadius - rootRadius), a0 + pitch * (0.4 + 0.1 * f)));
        }
        for (int k = 0; k < arcPoints; ++k) profile.push_back(polar(tipRadius, a0 + pitch * (0.5 + 0.4 * k / arcPoints)));
        for (int k = 0; k < arcPoints; ++k) {
            const double f = static_cast<double>(k) / arcPoints;
            profile.push_back(polar(tipRadius - f * (tipRadius - rootRadius), a0 + pitch * (0.9 + 0.1 * f)));
        }
    }
    Mesh m;
    addWall(m, profile, thickness, rings, true);
    // Caps: fans from the axis (the profile is star-shaped about it).
    const int n = static_cast<int>(profile.size());
    const int c0 = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(0, 0, 0);
    m.vertices.emplace_back(0, 0, thickness);
    for (int i = 0; i < n; ++i) {
        const int b = wallVertex(0, i, 0, n, rings), b2 = wallVertex(0, i + 1, 0, n, rings);
        m.triangles.push_back({c0, b2, b});
        m.triangles.push_back({c0 + 1, b + rings, b2 + rings});
    }
    return m;
}

Mesh openTubeMesh(double radius, double length, int segments, int rings) {
    Mesh m;
    addWall(m, polygon(radius / std::cos(M_PI / segments), segments), length, rings, false);
    return m;
}

}  // namespace unbolt
