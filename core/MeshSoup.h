#pragma once
// Scenes written the way users bring meshes: one triangle soup per part (unwelded float32 STL), every face
// double-sided, no faces inside the part, so that the shells are open wherever pieces met.
#include <filesystem>

#include "core/Scene.h"

namespace unbolt {

/// The triangles of a part's pieces that lie on its boundary: a triangle is left out when its centroid lies on a
/// face of another piece of the part facing the other way (two pieces touching there: inside the part). Where
/// pieces meet along part of a face, the triangles whose centroid is covered go and the others stay: the shell
/// is open there, with flaps inside, as exported CAD surfaces often are.
Mesh boundarySoup(const Part& part);

/// Writes `mesh` as binary STL in float32, each triangle twice (both windings: a double-sided face), vertices
/// not shared. Throws InputError when the file cannot be written.
void writeStlSoup(const Mesh& mesh, const std::filesystem::path& file);

/// Writes the scene into `folder` as 0.stl (moving), 1.stl, ... (boundarySoup + writeStlSoup) and scenario.json
/// (units, moving file, rotation, penetration tolerance): an assembly folder as a user's CAD export would give.
void exportSoup(const Scene& scene, const std::filesystem::path& folder);

}  // namespace unbolt
