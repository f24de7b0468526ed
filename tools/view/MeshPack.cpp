#include "tools/view/MeshPack.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <unordered_map>

#include "tools/view/Page.h"

namespace unbolt::view {

namespace {

/// One clustering pass at cell size `cell`.
Mesh cluster(const Mesh& mesh, const Eigen::Vector3d& origin, double cell) {
    struct Acc {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int count = 0, index = -1;
    };
    std::unordered_map<std::uint64_t, Acc> cells;
    std::vector<std::uint64_t> keyOf(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Eigen::Vector3d q = ((mesh.vertices[i] - origin) / cell).array().floor();
        const auto key = (std::uint64_t(q.x()) & 0x1fffff) | ((std::uint64_t(q.y()) & 0x1fffff) << 21) |
                         ((std::uint64_t(q.z()) & 0x1fffff) << 42);
        keyOf[i] = key;
        Acc& a = cells[key];
        a.sum += mesh.vertices[i];
        ++a.count;
    }
    Mesh out;
    std::vector<int> remap(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        Acc& a = cells[keyOf[i]];
        if (a.index < 0) {
            a.index = static_cast<int>(out.vertices.size());
            out.vertices.push_back(a.sum / a.count);
        }
        remap[i] = a.index;
    }
    std::set<std::array<int, 3>> seen;
    for (const auto& t : mesh.triangles) {
        const std::array<int, 3> r = {remap[t[0]], remap[t[1]], remap[t[2]]};
        if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
        std::array<int, 3> key = r;
        std::sort(key.begin(), key.end());
        if (seen.insert(key).second) out.triangles.push_back(r);
    }
    return out;
}

template <typename T>
void put(std::string& bytes, T value) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    bytes.append(b, sizeof(T));
}

}  // namespace

Mesh decimateForDisplay(const Mesh& mesh, std::size_t maxTriangles) {
    if (mesh.triangles.size() <= maxTriangles || maxTriangles == 0) return mesh;
    const Aabb box = mesh.bounds();
    const Eigen::Vector3d size = box.size();
    // A cell grid of about maxTriangles / 2 surface cells to begin with: each cell keeps about two triangles.
    double area = 2 * (size.x() * size.y() + size.y() * size.z() + size.z() * size.x());
    double cell = std::sqrt(std::max(area, 1e-300) / (0.5 * static_cast<double>(maxTriangles)));
    Mesh out = cluster(mesh, box.min, cell);
    for (int i = 0; i < 40 && out.triangles.size() > maxTriangles; ++i) {
        cell *= 1.25;
        out = cluster(mesh, box.min, cell);
    }
    return out;
}

nlohmann::json packMesh(const Mesh& mesh) {
    std::string bytes;
    bytes.reserve(mesh.vertices.size() * 12 + mesh.triangles.size() * 12);
    for (const auto& v : mesh.vertices)
        for (int k = 0; k < 3; ++k) put(bytes, static_cast<float>(v[k]));
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) put(bytes, static_cast<std::uint32_t>(t[k]));
    return {{"vertices", mesh.vertices.size()}, {"triangles", mesh.triangles.size()}, {"data", deflateBase64(bytes)}};
}

nlohmann::json packPieces(const std::vector<ConvexPiece>& pieces, std::size_t maxTriangles) {
    std::vector<Mesh> meshes;
    std::size_t total = 0;
    for (const auto& p : pieces) {
        Mesh m;
        m.vertices = p.points;
        m.triangles = p.triangles;
        if (m.triangles.empty() && p.points.size() == 3) m.triangles.push_back({0, 1, 2});
        total += m.triangles.size();
        meshes.push_back(std::move(m));
    }
    Mesh all;
    std::vector<std::size_t> starts;
    for (Mesh& m : meshes) {
        if (total > maxTriangles) {  // each piece its share of the budget (a piece of a few triangles stays whole)
            const auto share = static_cast<std::size_t>(static_cast<double>(m.triangles.size()) * maxTriangles / total);
            m = decimateForDisplay(m, std::max<std::size_t>(share, 12));
        }
        starts.push_back(all.vertices.size());
        all.append(m);
    }
    if (all.triangles.size() > maxTriangles) return nullptr;
    nlohmann::json j = packMesh(all);
    j["piece_vertices"] = starts;
    return j;
}

}  // namespace unbolt::view
