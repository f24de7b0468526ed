#pragma once
// Procedural closed and open meshes tessellated the way CAD exporters do (long thin triangles along every
// cylinder): for tests and the load benchmark (bench_load).
#include "core/Mesh.h"

namespace unbolt {

/// Regular prism along z, circumscribed radius `radius`, from z0 to z1 (closed, convex, outward).
Mesh prismMesh(double radius, double z0, double z1, int segments);

/// One watertight non-convex shell: a pipe along z from 0 to `length` with `segments` sides (the inner
/// radius is the bore polygon's apothem), its walls cut into `rings` bands along z (each band two slivers
/// per side): segments * (4 rings + 4) triangles.
Mesh pipeMesh(double innerRadius, double outerRadius, double length, int segments, int rings = 1);

/// A closed spur gear along z from 0 to `thickness`: `teeth` trapezoid teeth between rootRadius and
/// tipRadius, each tooth's root and tip arcs cut into `arcPoints` segments, the flanks into `arcPoints`
/// too, the side wall into `rings` bands: 4 teeth arcPoints (2 rings + 2) triangles.
Mesh gearMesh(double rootRadius, double tipRadius, double thickness, int teeth, int arcPoints, int rings);

/// An open shell: the side wall of a cylinder along z (radius the apothem of its `segments`-gon), no end caps,
/// `rings` bands: 2 segments rings triangles, faces towards the axis.
Mesh openTubeMesh(double radius, double length, int segments, int rings);

}  // namespace unbolt
