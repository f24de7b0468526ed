// The intake repair of exported meshes: weld, degenerate and duplicated faces, orientation.
#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "core/Errors.h"
#include "core/Mesh.h"

namespace unbolt {

namespace {

struct CellHash {
    std::size_t operator()(const std::array<long long, 3>& k) const {
        return static_cast<std::size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
};

std::uint64_t edgeKey(int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace

Mesh weldVertices(const Mesh& mesh, double tolerance) {
    // Hash grid of cell `tolerance`: a vertex joins the first kept vertex within `tolerance` in its own or
    // one of the 26 neighbouring cells, so copies straddling a cell boundary are joined too.
    Mesh out;
    std::vector<int> remap(mesh.vertices.size());
    if (!(tolerance > 0)) {
        out.vertices = mesh.vertices;
        for (std::size_t i = 0; i < remap.size(); ++i) remap[i] = static_cast<int>(i);
    } else {
        std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> cells;
        const double inv = 1.0 / tolerance, tol2 = tolerance * tolerance;
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
            const auto& v = mesh.vertices[i];
            const std::array<long long, 3> key{static_cast<long long>(std::floor(v.x() * inv)),
                                               static_cast<long long>(std::floor(v.y() * inv)),
                                               static_cast<long long>(std::floor(v.z() * inv))};
            int found = -1;
            for (int dx = -1; dx <= 1 && found < 0; ++dx)
                for (int dy = -1; dy <= 1 && found < 0; ++dy)
                    for (int dz = -1; dz <= 1 && found < 0; ++dz) {
                        auto it = cells.find({key[0] + dx, key[1] + dy, key[2] + dz});
                        if (it == cells.end()) continue;
                        for (int k : it->second)
                            if ((out.vertices[k] - v).squaredNorm() <= tol2) {
                                found = k;
                                break;
                            }
                    }
            if (found < 0) {
                found = static_cast<int>(out.vertices.size());
                out.vertices.push_back(v);
                cells[key].push_back(found);
            }
            remap[i] = found;
        }
    }
    for (const auto& t : mesh.triangles) {
        std::array<int, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
        if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) out.triangles.push_back(r);
    }
    return out;
}

double weldToleranceFor(const Mesh& mesh) {
    const Aabb box = mesh.bounds();
    if (box.empty()) return 0.0;
    const double magnitude = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
    return 1e-6 * std::max(box.largestExtent(), magnitude);
}

namespace {

/// Makes the faces of each edge-connected closed component consistently wound (breadth-first over shared
/// edges), then outward (positive signed volume). Returns the number of faces re-wound.
std::size_t orientClosedComponents(Mesh& mesh) {
    const std::size_t n = mesh.triangles.size();
    std::unordered_map<std::uint64_t, std::vector<int>> facesOfEdge;
    facesOfEdge.reserve(3 * n);
    for (std::size_t f = 0; f < n; ++f)
        for (int k = 0; k < 3; ++k)
            facesOfEdge[edgeKey(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3])].push_back(static_cast<int>(f));
    // Does face f traverse the directed edge a->b?
    auto traverses = [&](int f, int a, int b) {
        const auto& t = mesh.triangles[f];
        for (int k = 0; k < 3; ++k)
            if (t[k] == a && t[(k + 1) % 3] == b) return true;
        return false;
    };
    std::vector<int> component(n, -1);
    std::size_t flipped = 0;
    int next = 0;
    for (std::size_t seed = 0; seed < n; ++seed) {
        if (component[seed] >= 0) continue;
        std::vector<int> faces{static_cast<int>(seed)};
        component[seed] = next;
        bool closed = true;
        std::queue<int> todo;
        todo.push(static_cast<int>(seed));
        while (!todo.empty()) {
            const int f = todo.front();
            todo.pop();
            for (int k = 0; k < 3; ++k) {
                const int a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
                const auto& shared = facesOfEdge[edgeKey(a, b)];
                if (shared.size() != 2) {
                    closed = false;
                    if (shared.size() > 2) continue;  // non-manifold edge: no orientation is implied across it
                }
                for (int g : shared) {
                    if (g == f || component[g] >= 0) continue;
                    // Consistent neighbours traverse the shared edge in opposite directions.
                    if (traverses(g, a, b)) {
                        std::swap(mesh.triangles[g][1], mesh.triangles[g][2]);
                        ++flipped;
                    }
                    component[g] = next;
                    faces.push_back(g);
                    todo.push(g);
                }
            }
        }
        if (closed) {
            double volume = 0.0;
            for (int f : faces) {
                const auto& t = mesh.triangles[f];
                volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
            }
            if (volume < 0) {
                for (int f : faces) std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
                flipped += faces.size();
            }
        }
        ++next;
    }
    return flipped;
}

/// Counts the components as the convex pieces see them (connectedComponents: faces joined through shared
/// vertices), closed or open (an edge not shared by exactly two faces), and the open edges.
void countComponents(const Mesh& mesh, MeshRepair& r) {
    const std::vector<int> component = componentOfTriangles(mesh);
    std::unordered_map<std::uint64_t, int> uses;
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) ++uses[edgeKey(t[k], t[(k + 1) % 3])];
    const int n = component.empty() ? 0 : *std::max_element(component.begin(), component.end()) + 1;
    std::vector<char> open(static_cast<std::size_t>(n), 0);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k)
            if (uses[edgeKey(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3])] != 2) open[component[f]] = 1;
    const auto opened = static_cast<std::size_t>(std::count(open.begin(), open.end(), 1));
    r.openComponents += opened;
    r.closedComponents += open.size() - opened;
    for (const auto& [key, count] : uses) r.openEdges += count != 2;
}

}  // namespace

Mesh repairMesh(const Mesh& raw, MeshRepair* report) {
    MeshRepair local;
    MeshRepair& r = report ? *report : local;
    r.weldTolerance = weldToleranceFor(raw);
    const Mesh welded = weldVertices(raw, r.weldTolerance);
    r.weldedVertices += raw.vertices.size() - welded.vertices.size();
    r.degenerateFaces += raw.triangles.size() - welded.triangles.size();  // indices joined by the weld

    Mesh out;
    out.vertices = welded.vertices;
    const double extent = std::max(welded.bounds().largestExtent(), 1e-300);
    const double minArea2 = std::pow(1e-12 * extent * extent, 2);  // |cross|^2 below this: no area
    std::unordered_map<std::uint64_t, int> seen;  // sorted vertex triple -> first face
    for (const auto& t : welded.triangles) {
        const Eigen::Vector3d& a = welded.vertices[t[0]];
        if ((welded.vertices[t[1]] - a).cross(welded.vertices[t[2]] - a).squaredNorm() <= minArea2) {
            ++r.degenerateFaces;
            continue;
        }
        std::array<int, 3> s = t;
        std::sort(s.begin(), s.end());
        const std::uint64_t key = (static_cast<std::uint64_t>(s[0]) * 0x9E3779B97F4A7C15ULL) ^
                                  (static_cast<std::uint64_t>(s[1]) * 0xC2B2AE3D27D4EB4FULL) ^
                                  (static_cast<std::uint64_t>(s[2]) * 0x165667B19E3779F9ULL);
        auto [it, fresh] = seen.emplace(key, static_cast<int>(out.triangles.size()));
        if (!fresh) {
            std::array<int, 3> o = out.triangles[it->second];
            std::sort(o.begin(), o.end());
            if (o == s) {  // the same face again (either winding): a double-sided export
                ++r.duplicateFaces;
                continue;
            }
        }
        out.triangles.push_back(t);
    }
    r.flippedFaces += orientClosedComponents(out);
    countComponents(out, r);
    return out;
}

Mesh orientOutward(const Mesh& mesh) {
    Mesh out = mesh;
    orientClosedComponents(out);
    return out;
}

Mesh prepareMeshObject(const Mesh& raw, const std::string& where, MeshRepair* report) {
    checkFiniteAndIndexed(raw, where);  // before welding, which indexes by the triangles
    Mesh object = repairMesh(raw, report);
    if (object.triangles.empty())
        throw InputError(where, "mesh has no triangles with area (all " + std::to_string(raw.triangles.size()) +
                                    " are degenerate)",
                         "export the part as a triangle mesh");
    return object;
}

std::string MeshRepair::summary() const {
    std::ostringstream out;
    const char* sep = "";
    auto item = [&](std::size_t n, const char* text) {
        if (n == 0) return;
        out << sep << text << " " << n;
        sep = ", ";
    };
    item(weldedVertices, "welded vertices");
    item(degenerateFaces, "degenerate faces dropped");
    item(duplicateFaces, "duplicated faces dropped");
    item(flippedFaces, "faces re-wound");
    if (openComponents > 0) out << sep << openComponentsText();
    const std::string s = out.str();
    return s.empty() ? "nothing to repair" : s;
}

std::string MeshRepair::openComponentsText() const {
    const bool one = openComponents == 1;
    std::ostringstream out;
    out << openComponents << (one ? " open component" : " open components") << " left (" << openEdges
        << " open edges): " << (one ? "its" : "their") << " surface is what another part must not cross";
    return out.str();
}

void MeshRepair::add(const MeshRepair& o) {
    weldedVertices += o.weldedVertices;
    degenerateFaces += o.degenerateFaces;
    duplicateFaces += o.duplicateFaces;
    flippedFaces += o.flippedFaces;
    closedComponents += o.closedComponents;
    openComponents += o.openComponents;
    openEdges += o.openEdges;
    weldTolerance = std::max(weldTolerance, o.weldTolerance);
}

}  // namespace unbolt
