#pragma once
// Triangle meshes and axis-aligned boxes: the geometric vocabulary of core/.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace unbolt {

/// Axis-aligned bounding box; empty() until a point is added.
struct Aabb {
    Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

    bool empty() const { return (min.array() > max.array()).any(); }
    void add(const Eigen::Vector3d& p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    void add(const Aabb& b) {
        if (!b.empty()) {
            add(b.min);
            add(b.max);
        }
    }
    Eigen::Vector3d size() const { return empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(max - min); }
    Eigen::Vector3d center() const { return 0.5 * (min + max); }
    double largestExtent() const { return size().maxCoeff(); }
    /// True when `other` lies inside this box (boundaries included).
    bool contains(const Aabb& other) const {
        return (other.min.array() >= min.array()).all() && (other.max.array() <= max.array()).all();
    }
};

/// Indexed triangle mesh. Triangles are counter-clockwise seen from outside for closed meshes.
struct Mesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;

    bool empty() const { return triangles.empty(); }
    Aabb bounds() const;
    /// Appends `other` (indices shifted).
    void append(const Mesh& other);
    /// Enclosed volume (divergence theorem); negative when the triangles face inwards.
    double signedVolume() const;
    /// Stable 64-bit FNV-1a hash of vertices and triangles, for caches.
    std::uint64_t hash() const;
};

/// Merges vertices closer than `tolerance` (exporters often duplicate vertices per face).
Mesh weldVertices(const Mesh& mesh, double tolerance);

/// Splits a mesh into its edge-connected components.
std::vector<Mesh> connectedComponents(const Mesh& mesh);

/// Number of edges not shared by exactly two triangles (0 for a closed, edge-manifold mesh).
std::size_t countOpenEdges(const Mesh& mesh);

/// True when the closed mesh is convex: no vertex lies outside any face plane by more than `tolerance`.
bool isConvex(const Mesh& mesh, double tolerance);

/// Throws InputError (naming `where`) for an empty mesh, non-finite vertices, degenerate indices or open edges.
void validateClosedMesh(const Mesh& mesh, const std::string& where);

/// One object as read from a file, made usable: checked for finite coordinates and valid indices, vertices
/// closer than 1e-9 of its extent welded, then validateClosedMesh. Throws InputError naming `where`.
Mesh prepareMeshObject(const Mesh& raw, const std::string& where);

}  // namespace unbolt
