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

/// Closed axis-aligned box from `lo` to `hi`, 12 triangles wound outward.
Mesh boxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// Merges vertices closer than `tolerance` (exporters often duplicate vertices per face). Vertices in
/// neighbouring grid cells are merged too, so two copies straddling a cell boundary are joined.
Mesh weldVertices(const Mesh& mesh, double tolerance);

/// Splits a mesh into its edge-connected components.
std::vector<Mesh> connectedComponents(const Mesh& mesh);
/// Per triangle, the index of its component in connectedComponents(mesh).
std::vector<int> componentOfTriangles(const Mesh& mesh);

/// Number of edges not shared by exactly two triangles (0 for a closed, edge-manifold mesh).
std::size_t countOpenEdges(const Mesh& mesh);

/// True when the closed mesh is convex: no vertex lies outside any face plane by more than `tolerance`, plus
/// what the rounding of its coordinates (coordinateRounding) can make a plane test err by; so a convex part far
/// from the origin, read from float32, stays convex (its piece, the hull, can only be larger than the solid).
bool isConvex(const Mesh& mesh, double tolerance);
/// The rounding a mesh's coordinates may carry from a single-precision file (binary STL stores float32):
/// 2 float epsilons of its largest coordinate (assumed for every mesh: a double-precision one loses nothing).
double coordinateRounding(const Mesh& mesh);

/// Throws InputError (naming `where`) for an empty mesh, a NaN/infinite coordinate or an index past the vertices.
void checkFiniteAndIndexed(const Mesh& mesh, const std::string& where);

/// True when every edge is shared by exactly two faces (a watertight, edge-manifold mesh). (every edge shared by exactly two faces).
bool isClosed(const Mesh& mesh);

/// Throws InputError (naming `where`) for an empty mesh, non-finite vertices, degenerate indices or open edges.
void validateClosedMesh(const Mesh& mesh, const std::string& where);

/// What the intake repaired in one mesh object (each count is what was removed or changed).
struct MeshRepair {
    std::size_t weldedVertices = 0;    ///< vertices merged into a neighbour within the weld tolerance
    std::size_t degenerateFaces = 0;   ///< faces with a repeated vertex or no area, dropped
    std::size_t duplicateFaces = 0;    ///< faces repeating another's vertices (either winding), dropped
    std::size_t flippedFaces = 0;      ///< faces re-wound so each closed component is consistent and outward
    /// Components after repair as the convex pieces take them (faces joined through shared vertices,
    /// connectedComponents): closed (every edge shared by exactly two faces) or open (represented by their surface).
    std::size_t closedComponents = 0;
    std::size_t openComponents = 0;
    std::size_t openEdges = 0;         ///< edges not shared by exactly two faces (all in open components)
    double weldTolerance = 0.0;

    bool changedAnything() const { return weldedVertices + degenerateFaces + duplicateFaces + flippedFaces > 0; }
    /// One line, e.g. "welded vertices 120, duplicated faces dropped 384, 2 open components left (12 open edges):
    /// their surface is what another part must not cross"; "nothing to repair".
    std::string summary() const;
    /// Its part on the open components, e.g. "2 open components left (12 open edges): their surface is what
    /// another part must not cross" (the load's warning says the same).
    std::string openComponentsText() const;
    void add(const MeshRepair& other);
};

/// Weld tolerance for a mesh: relative to its extent and above single-precision rounding of its
/// largest coordinate (assimp stores floats), 1e-6 of the larger of the two.
double weldToleranceFor(const Mesh& mesh);

/// The intake repair of exported meshes: weld (weldToleranceFor), drop degenerate faces, drop duplicated
/// faces (the same three vertices in either winding: double-sided exports), then orient every closed
/// component consistently and outward (positive volume). Open components are kept as they are.
Mesh repairMesh(const Mesh& mesh, MeshRepair* report = nullptr);

/// Only the last step of repairMesh: every closed component wound consistently and outward.
Mesh orientOutward(const Mesh& mesh);

/// One object as read from a file, made usable: checked for finite coordinates and valid indices (throws
/// InputError naming `where`), then repairMesh. An object that stays open is NOT an error: it is
/// represented by its surface (see Decomposition.h).
Mesh prepareMeshObject(const Mesh& raw, const std::string& where, MeshRepair* report = nullptr);

}  // namespace unbolt
