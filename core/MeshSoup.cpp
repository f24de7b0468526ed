#include "core/MeshSoup.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/AssemblyFolder.h"
#include "core/AtomicFile.h"
#include "core/Errors.h"

namespace unbolt {

namespace {

using Triangle = std::array<Eigen::Vector3d, 3>;

/// Whether p (on the triangle's plane) lies inside the triangle, within eps.
bool contains(const Triangle& t, const Eigen::Vector3d& n, const Eigen::Vector3d& p, double eps) {
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = t[(i + 1) % 3] - t[i];
        if (n.dot(e.cross(p - t[i])) < -eps * e.norm()) return false;
    }
    return true;
}

}  // namespace

Mesh boundarySoup(const Part& part) {
    struct Face {
        Triangle t;
        Eigen::Vector3d n;
        std::size_t piece;
    };
    std::vector<Face> faces;
    double scale = 0.0;
    for (std::size_t i = 0; i < part.pieces.size(); ++i) {
        const Mesh m = part.pieces[i].toMesh();
        for (const auto& tri : m.triangles) {
            Face f{{m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]}, Eigen::Vector3d::Zero(), i};
            const Eigen::Vector3d n = (f.t[1] - f.t[0]).cross(f.t[2] - f.t[0]);
            if (n.norm() == 0.0) continue;
            f.n = n.normalized();
            for (const auto& v : f.t) scale = std::max(scale, v.cwiseAbs().maxCoeff());
            faces.push_back(f);
        }
    }
    const double eps = 1e-9 * std::max(1.0, scale);
    Mesh out;
    for (const Face& f : faces) {
        const Eigen::Vector3d g = (f.t[0] + f.t[1] + f.t[2]) / 3.0;
        bool inside = false;
        for (const Face& o : faces) {
            if (o.piece == f.piece || f.n.dot(o.n) > -1.0 + 1e-9) continue;
            if (std::abs(o.n.dot(g - o.t[0])) > eps) continue;
            if (contains(o.t, o.n, g, eps)) {
                inside = true;
                break;
            }
        }
        if (inside) continue;
        const int base = static_cast<int>(out.vertices.size());
        for (const auto& v : f.t) out.vertices.push_back(v);
        out.triangles.push_back({base, base + 1, base + 2});
    }
    return out;
}

void writeStlSoup(const Mesh& mesh, const std::filesystem::path& file) {
    std::string bytes(80, '\0');
    std::memcpy(bytes.data(), "unbolt triangle soup (double-sided, unwelded)", 45);
    const auto count = static_cast<std::uint32_t>(2 * mesh.triangles.size());
    bytes.append(reinterpret_cast<const char*>(&count), 4);
    auto put = [&](const Eigen::Vector3d& v) {
        const float xyz[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
        bytes.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
    };
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
        const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
        const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
        const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
        for (int side = 0; side < 2; ++side) {
            put(side == 0 ? n : Eigen::Vector3d(-n));
            put(a);
            if (side == 0) put(b), put(c);
            else put(c), put(b);
            bytes.append(2, '\0');  // attribute byte count
        }
    }
    writeFileAtomic(file, bytes);
}

void exportSoup(const Scene& scene, const std::filesystem::path& folder) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw InputError(folder.string(), "cannot create folder: " + ec.message());
    for (std::size_t i = 0; i < scene.parts.size(); ++i)
        writeStlSoup(boundarySoup(scene.parts[i]), folder / (std::to_string(i) + ".stl"));
    writeScenarioFile(scene, folder, "0.stl");
}

}  // namespace unbolt
