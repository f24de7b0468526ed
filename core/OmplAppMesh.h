#pragma once
// A .cfg problem's mesh coordinates at the precision the file writes them. assimp (and so OMPL.app) reads
// Collada and OBJ coordinates in single precision; unbolt reads the same file through assimp for its structure
// (objects, triangles, repair) and then gives every vertex back the decimal value the file wrote for it.
#include <filesystem>

#include "core/Scene.h"

namespace unbolt {

/// Replaces each vertex of `part` (its objects as loadPartMesh read them from `file`, and its mesh, their
/// concatenation) by the decimal value written in `file` whose single-precision reading (assimp's own parser) is
/// that vertex. The written values are an OBJ file's `v` lines (grouped by `o`/`g` block) or a Collada file's
/// <float_array>s taken three at a time (one group each). An object takes its values from the first group, after
/// the previous object's, that holds all of its vertices, so two objects whose values share a reading stay apart;
/// else each vertex from the whole file where one value alone reads as it; else it stays as assimp read it.
/// A restored value always reads as the vertex it replaces, so it is at worst another value within single-precision
/// rounding of it. Other formats are left alone. Returns the number of vertices restored.
std::size_t restoreWrittenCoordinates(Part& part, const std::filesystem::path& file);

}  // namespace unbolt
