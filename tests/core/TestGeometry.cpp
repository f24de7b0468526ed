#include "tests/core/TestGeometry.h"

#include <cmath>
#include <unistd.h>

#include <fstream>

namespace unbolt::test {


Part boxPart(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    Part p;
    p.name = name;
    p.source = "test";
    p.mesh = boxMesh(lo, hi);
    p.pieces.push_back(ConvexPiece::fromMesh(p.mesh));
    return p;
}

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

Mesh pipeMesh(double innerRadius, double outerRadius, double length, int segments) {
    // Inner polygon has apothem innerRadius: circumradius innerRadius / cos(pi/n).
    const double ri = innerRadius / std::cos(M_PI / segments);
    Mesh m;
    for (int i = 0; i < segments; ++i) {
        const double a = 2 * M_PI * i / segments;
        const double c = std::cos(a), s = std::sin(a);
        m.vertices.emplace_back(outerRadius * c, outerRadius * s, 0);       // 4i: outer bottom
        m.vertices.emplace_back(outerRadius * c, outerRadius * s, length);  // 4i+1: outer top
        m.vertices.emplace_back(ri * c, ri * s, 0);                         // 4i+2: inner bottom
        m.vertices.emplace_back(ri * c, ri * s, length);                    // 4i+3: inner top
    }
    for (int i = 0; i < segments; ++i) {
        const int j = (i + 1) % segments;
        const int ob = 4 * i, ot = 4 * i + 1, ib = 4 * i + 2, it = 4 * i + 3;
        const int ob2 = 4 * j, ot2 = 4 * j + 1, ib2 = 4 * j + 2, it2 = 4 * j + 3;
        m.triangles.push_back({ob, ob2, ot2});  // outer wall, facing out
        m.triangles.push_back({ob, ot2, ot});
        m.triangles.push_back({ib, it2, ib2});  // inner wall, facing the axis
        m.triangles.push_back({ib, it, it2});
        m.triangles.push_back({ot, ot2, it2});  // top annulus, facing +z
        m.triangles.push_back({ot, it2, it});
        m.triangles.push_back({ob, ib2, ob2});  // bottom annulus, facing -z
        m.triangles.push_back({ob, ib, ib2});
    }
    return m;
}

std::shared_ptr<Scene> twoPartScene(Part moving, Part fixed, const std::string& name) {
    auto s = std::make_shared<Scene>();
    s->name = name;
    s->parts.push_back(std::move(moving));
    s->parts.push_back(std::move(fixed));
    return s;
}

std::filesystem::path freshDir(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / ("unbolt-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void writeText(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
}

}  // namespace unbolt::test
