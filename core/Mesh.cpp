#include "core/Mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>

#include "core/ConvexPiece.h"
#include "core/Errors.h"
#include "core/Fnv1a.h"

namespace unbolt {

Aabb Mesh::bounds() const {
    Aabb box;
    for (const auto& v : vertices) box.add(v);
    return box;
}

Mesh boxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    Mesh m;
    for (int i = 0; i < 8; ++i)
        m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

void Mesh::append(const Mesh& other) {
    const int offset = static_cast<int>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

double Mesh::signedVolume() const {
    double volume = 0.0;
    for (const auto& t : triangles)
        volume += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
    return volume / 6.0;
}

std::uint64_t Mesh::hash() const {
    Fnv1a h;
    for (const auto& v : vertices) h.mix(v.data(), 3 * sizeof(double));
    for (const auto& t : triangles) h.mix(t.data(), 3 * sizeof(int));
    return h.value;
}

namespace {
std::uint64_t edgeKey(int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}
}  // namespace

std::size_t countOpenEdges(const Mesh& mesh) {
    std::unordered_map<std::uint64_t, int> uses;
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) ++uses[edgeKey(t[k], t[(k + 1) % 3])];
    std::size_t open = 0;
    for (const auto& [key, n] : uses) open += (n != 2);
    return open;
}

std::vector<int> componentOfTriangles(const Mesh& mesh) {
    // Union-find over vertices joined by triangle edges; components numbered in order of first triangle.
    std::vector<int> parent(mesh.vertices.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&parent](int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    for (const auto& t : mesh.triangles) {
        parent[find(t[1])] = find(t[0]);
        parent[find(t[2])] = find(t[0]);
    }
    std::unordered_map<int, int> numberOf;
    std::vector<int> component(mesh.triangles.size());
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        component[f] = numberOf.emplace(find(mesh.triangles[f][0]), static_cast<int>(numberOf.size())).first->second;
    return component;
}

std::vector<Mesh> connectedComponents(const Mesh& mesh) {
    const std::vector<int> component = componentOfTriangles(mesh);
    std::vector<Mesh> components;
    std::vector<std::unordered_map<int, int>> localIndex;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const auto c = static_cast<std::size_t>(component[f]);
        if (c == components.size()) {
            components.emplace_back();
            localIndex.emplace_back();
        }
        Mesh& m = components[c];
        auto& index = localIndex[c];
        std::array<int, 3> local{};
        for (int k = 0; k < 3; ++k) {
            const int v = mesh.triangles[f][k];
            auto [vi, fresh] = index.emplace(v, static_cast<int>(m.vertices.size()));
            if (fresh) m.vertices.push_back(mesh.vertices[v]);
            local[k] = vi->second;
        }
        m.triangles.push_back(local);
    }
    return components;
}

double coordinateRounding(const Mesh& mesh) {
    double largest = 0.0;
    for (const auto& v : mesh.vertices) largest = std::max(largest, v.cwiseAbs().maxCoeff());
    return 2.0 * std::numeric_limits<float>::epsilon() * largest;
}

namespace {
/// How far a vertex at `reach` from triangle (a, b, c) may seem in front of its plane when every coordinate
/// carries `rounding`: both points move (2 r), and the plane tilts by up to 2 r over the triangle's smallest
/// altitude (a CAD sliver, far from the origin, tilts most).
double planeSlack(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double twiceArea,
                  double reach, double rounding) {
    if (rounding <= 0) return 0.0;
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const double altitude = twiceArea / std::max(longest, 1e-300);
    return 2.0 * rounding * (1.0 + reach / std::max(altitude, 1e-300));
}

/// The necessary local condition, in O(T): across every edge the neighbouring face's far vertex lies
/// behind the face plane (within `tolerance`). Rejects a non-convex mesh (a bore, a gear tooth) at once.
bool locallyConvex(const Mesh& mesh, double orientation, double tolerance, double rounding) {
    std::unordered_map<std::uint64_t, std::array<int, 2>> faces;  // edge -> up to two faces
    faces.reserve(3 * mesh.triangles.size());
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            auto [it, fresh] = faces.emplace(edgeKey(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3]),
                                             std::array<int, 2>{static_cast<int>(f), -1});
            if (!fresh) it->second[1] = static_cast<int>(f);
        }
    for (const auto& [key, pair] : faces) {
        if (pair[1] < 0) continue;
        for (int side = 0; side < 2; ++side) {
            const auto& t = mesh.triangles[pair[side]];
            const auto& o = mesh.triangles[pair[1 - side]];
            const Eigen::Vector3d& a = mesh.vertices[t[0]];
            Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a) * orientation;
            const double len = n.norm();
            if (len < 1e-300) continue;
            n /= len;
            for (int v : o) {
                const double slack = planeSlack(a, mesh.vertices[t[1]], mesh.vertices[t[2]], len,
                                                (mesh.vertices[v] - a).norm(), rounding);
                if (n.dot(mesh.vertices[v] - a) > tolerance + slack) return false;
            }
        }
    }
    return true;
}
}  // namespace

bool isConvex(const Mesh& mesh, double tolerance) {
    if (mesh.triangles.size() < 4) return false;
    const double orientation = mesh.signedVolume() >= 0 ? 1.0 : -1.0;
    const double rounding = coordinateRounding(mesh);
    if (!locallyConvex(mesh, orientation, tolerance, rounding)) return false;
    // Locally convex within the tolerance can still be globally concave by more (a fine bore bends by less
    // than the tolerance at every edge). The solid lies in its hull; if the hull left it by at most the
    // tolerance anywhere, the difference would fit in a skin of that thickness under the hull's surface:
    // a larger volume difference proves a concavity, in O(V log V).
    {
        const ConvexPiece hull = ConvexPiece::fromPoints(mesh.vertices);
        const Mesh h = hull.toMesh();
        double area = 0.0;
        for (const auto& t : h.triangles)
            area += 0.5 * (h.vertices[t[1]] - h.vertices[t[0]]).cross(h.vertices[t[2]] - h.vertices[t[0]]).norm();
        // (btConvexHullComputer moves its vertices by up to ~1e-5 of the extent: a thousandth of the volume
        // is slack, so only a clear concavity is rejected here; the full test below decides the rest.)
        const double hullVolume = std::abs(h.signedVolume());
        if (hullVolume - std::abs(mesh.signedVolume()) > std::max((tolerance + 2.0 * rounding) * area, 1e-3 * hullVolume))
            return false;
    }
    // Then the full test, every vertex behind every face plane.
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d& a = mesh.vertices[t[0]];
        Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a) * orientation;
        const double len = n.norm();
        if (len < 1e-300) continue;  // degenerate sliver: says nothing about convexity
        n /= len;
        const Eigen::Vector3d& b = mesh.vertices[t[1]];
        const Eigen::Vector3d& c = mesh.vertices[t[2]];
        for (const auto& v : mesh.vertices) {
            const double d = n.dot(v - a);
            if (d > tolerance && d > tolerance + planeSlack(a, b, c, len, (v - a).norm(), rounding)) return false;
        }
    }
    return true;
}

/// Empty, non-finite or out-of-range indices: what must be caught before any geometry is computed.
void checkFiniteAndIndexed(const Mesh& mesh, const std::string& where) {
    if (mesh.vertices.empty() || mesh.triangles.empty())
        throw InputError(where, "mesh has no triangles", "export the part as a closed triangle mesh");
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        if (!mesh.vertices[i].allFinite())
            throw InputError(where, "vertex " + std::to_string(i) + " has a NaN or infinite coordinate",
                             "repair the mesh in a CAD or mesh tool");
    const auto n = static_cast<long long>(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
        for (int k : mesh.triangles[i])
            if (k < 0 || k >= n)
                throw InputError(where, "triangle " + std::to_string(i) + " refers to a missing vertex",
                                 "repair the mesh");
}

bool isClosed(const Mesh& mesh) { return !mesh.empty() && countOpenEdges(mesh) == 0; }

void validateClosedMesh(const Mesh& mesh, const std::string& where) {
    checkFiniteAndIndexed(mesh, where);
    const std::size_t open = countOpenEdges(mesh);
    if (open > 0)
        throw InputError(where,
                         "mesh is not watertight (" + std::to_string(open) +
                             " edges are not shared by exactly two triangles)",
                         "close the holes (e.g. MeshLab 'Close Holes') and export again");
}

}  // namespace unbolt
