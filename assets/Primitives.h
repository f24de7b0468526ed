#pragma once
// Exact convex building blocks for the built-in scenarios.
//
// Every solid here is a union of convex polytopes ("pieces"), each given exactly by construction
// (no approximate decomposition). A part's mesh is the concatenation of its pieces' closed meshes:
// closed and watertight (every edge shared by exactly two triangles of the same piece), consistently
// oriented, but not one manifold shell; pieces of one part touch or overlap along shared faces.
//
// Radii of curved surfaces. Curves are regular polygons with a fixed phase convention: for an
// n-gon the face (flat) normals point at angles phase + k 2 pi / n, the vertices sit half a step in
// between. Mating surfaces use the same n and phase, and both are sized by their APOTHEM (inscribed
// radius): a hole of nominal radius r has apothem r (it is never smaller than the real hole), a peg of
// nominal radius r - c has apothem r - c. The gap between mating flats is then exactly the nominal
// radial clearance c and nowhere smaller (c / cos(pi / n) at the corners). Choosing the peg's
// circumscribed radius as its nominal radius instead would widen the gap by (r - c)(1 - cos(pi / n)),
// which at r = 5 and 32 segments is 0.024 mm: half of a 0.05 mm clearance. Outer surfaces that mate
// nothing use whichever radius the caller asks for (RadiusKind).
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/ConvexPiece.h"
#include "core/Mesh.h"
#include "core/Scene.h"

namespace unbolt::assets {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
/// Convex polygon, counter-clockwise.
using Polygon2 = std::vector<Vec2>;

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// 2-D convex polygons
// ---------------------------------------------------------------------------------------------

enum class RadiusKind {
    Inscribed,      ///< the radius is the apothem: flats touch the nominal circle (holes, mating pegs)
    Circumscribed,  ///< the radius is the vertex radius: the polygon lies inside the nominal circle
};

/// Regular n-gon centred at `center`; face normals at phase + k 2pi/n.
Polygon2 regularPolygon(int n, double radius, RadiusKind kind, double phase = 0.0, const Vec2& center = Vec2::Zero());
/// Axis-aligned rectangle.
Polygon2 rectangle(const Vec2& min, const Vec2& max);
/// Keeps the part of a convex polygon with normal . p <= offset (Sutherland-Hodgman).
Polygon2 clipHalfPlane(const Polygon2& poly, const Vec2& normal, double offset);
/// Intersection of two convex polygons.
Polygon2 intersect(const Polygon2& a, const Polygon2& b);
/// poly minus the convex polygon `cut`, as convex polygons (one per edge of `cut` that poly crosses).
std::vector<Polygon2> subtract(const Polygon2& poly, const Polygon2& cut);
double area(const Polygon2& poly);
/// Convex hull of points, counter-clockwise (Andrew's monotone chain).
Polygon2 convexHull(std::vector<Vec2> points);
/// Smallest width of a convex polygon over its edge normals.
double width(const Polygon2& poly);

/// A hole through a plate: a polygon star-shaped with respect to `center` (each edge seen from the
/// centre under an angle below pi), e.g. a regular polygon or a bore with a keyway.
struct Hole {
    Vec2 center = Vec2::Zero();
    Polygon2 boundary;  ///< counter-clockwise; need not be convex, only star-shaped about center
    /// Radius that must stay clear of neighbouring holes' cells (default: largest vertex distance).
    double reach() const;
};
/// A round hole of nominal radius r (apothem r, n segments, flats at the phase convention above).
Hole roundHole(const Vec2& center, double radius, int segments, double phase = 0.0);

/// Convex decomposition of `outer` minus `holes`: the outer polygon is split into power-diagram cells
/// (one per hole, weights = hole reach^2, so each cell contains its hole), each cell into one wedge per
/// hole edge (cell inside the angle of the edge, beyond the edge's line). Pieces share edges exactly:
/// no gaps. Holes must lie inside outer and must not overlap.
std::vector<Polygon2> decomposePlate(const Polygon2& outer, const std::vector<Hole>& holes);

// ---------------------------------------------------------------------------------------------
// 3-D convex polytopes
// ---------------------------------------------------------------------------------------------

/// A convex polytope as face loops (counter-clockwise seen from outside).
class Polytope {
public:
    std::vector<std::vector<Vec3>> faces;

    /// Axis-aligned box.
    static Polytope box(const Vec3& min, const Vec3& max);
    /// A convex polygon in the xy-plane extruded from z0 to z1.
    static Polytope prism(const Polygon2& poly, double z0, double z1);
    /// The solid between two convex loops of equal size whose corresponding side quads are planar
    /// (prisms, frustums, torus segments). Orientation is fixed automatically.
    static Polytope loft(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

    /// Keeps the part with normal . x <= offset.
    Polytope clipped(const Vec3& normal, double offset) const;
    bool empty() const { return faces.size() < 4; }
    Polytope transformed(const Eigen::Isometry3d& T) const;
    /// Closed triangle mesh, vertices welded, collinear face vertices dropped, outward orientation.
    Mesh toMesh() const;
};

// ---------------------------------------------------------------------------------------------
// Solids made of pieces (all along +z in their own frame; place them with a transform)
// ---------------------------------------------------------------------------------------------

/// Regular n-gon prism along z: a cylinder of `radius` (RadiusKind as asked).
Polytope cylinder(int segments, double radius, RadiusKind kind, double z0, double z1, double phase = 0.0);
/// Plate (outer convex polygon) with holes, extruded from z0 to z1: decomposePlate pieces.
std::vector<Polytope> plateWithHoles(const Polygon2& outer, const std::vector<Hole>& holes, double z0, double z1);
/// Tube: round bore of apothem `innerRadius`, outer polygon of `outerRadius` (kind as asked), one
/// wedge piece per bore segment.
std::vector<Polytope> tube(int segments, double innerRadius, double outerRadius, RadiusKind outerKind, double z0,
                           double z1, double phase = 0.0);
/// Segments of a ring (torus) about the z axis through the origin: the cross-section `section`
/// (coordinates (rho, z), convex, in the half plane rho > 0) is swept from angle a0 to a1 in `segments`
/// steps. When `inscribed`, the section's rho is divided by cos(half step) so the chords' midpoints lie
/// on the nominal surface (an inner surface never comes closer to the axis than nominal rho).
std::vector<Polytope> ringSegments(const Polygon2& section, double a0, double a1, int segments, bool inscribed);

/// Collects pieces of one part.
class PartBuilder {
public:
    explicit PartBuilder(std::string name) : name_(std::move(name)) {}
    PartBuilder& add(const Polytope& piece, const Eigen::Isometry3d& T = Eigen::Isometry3d::Identity());
    PartBuilder& add(const std::vector<Polytope>& pieces, const Eigen::Isometry3d& T = Eigen::Isometry3d::Identity());
    std::size_t size() const { return pieces_.size(); }
    /// Part with source "built-in", mesh = all piece meshes appended, pieces scaled by `unit`.
    Part build(double unit = 1.0) const;

private:
    std::string name_;
    std::vector<Polytope> pieces_;
};

// ---------------------------------------------------------------------------------------------
// Transforms
// ---------------------------------------------------------------------------------------------

Eigen::Isometry3d translation(const Vec3& t);
/// Rotation by `angle` about `axis` (through the origin), then translation by t.
Eigen::Isometry3d rotation(const Vec3& axis, double angle, const Vec3& t = Vec3::Zero());
/// Frame whose z axis points along `axis` (x axis chosen perpendicular), origin at `origin`.
Eigen::Isometry3d alongAxis(const Vec3& axis, const Vec3& origin = Vec3::Zero());
/// Ring frame (a ring about local z, as ringSegments builds it) -> the ring standing in the world
/// xz-plane (axis y), centred at `center`.
Eigen::Isometry3d ringInXz(const Vec3& center = Vec3::Zero());

Mesh transformed(const Mesh& mesh, const Eigen::Isometry3d& T);
ConvexPiece transformed(const ConvexPiece& piece, const Eigen::Isometry3d& T);
/// Transforms mesh and pieces of a part.
Part transformed(const Part& part, const Eigen::Isometry3d& T);
/// Uniform scaling (unit conversion) of a part.
Part scaled(const Part& part, double factor);

}  // namespace unbolt::assets
