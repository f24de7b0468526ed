#pragma once
// Meshes as a page carries them: decimated for display where they are large (never for a verdict: the pages
// only draw), then float32 positions and uint32 indices, zlib-compressed and base64-encoded.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <vector>

#include "core/Mesh.h"
#include "core/ConvexPiece.h"

namespace unbolt::view {

/// Default triangle budget of one part as a page draws it (`unbolt view --display-triangles`).
constexpr std::size_t kDisplayTriangles = 60000;

/// `mesh` with at most `maxTriangles` triangles, by vertex clustering on a grid (each cell's vertices merged at
/// their mean; triangles that collapse or repeat dropped), the grid coarsened until the budget holds. A mesh
/// within the budget is returned as it is.
Mesh decimateForDisplay(const Mesh& mesh, std::size_t maxTriangles);

/// {"vertices", "triangles", "data"}: data = deflateBase64(float32 x y z per vertex, then uint32 a b c per
/// triangle), little-endian.
nlohmann::json packMesh(const Mesh& mesh);

/// A part's convex pieces as one packed mesh plus "piece_vertices" (the first vertex of each piece, so a page
/// colours them apart). Over `maxTriangles` together, each piece is decimated to its share of them; null JSON when
/// they still exceed it (many small pieces, e.g. one flat piece per triangle of an open surface).
nlohmann::json packPieces(const std::vector<ConvexPiece>& pieces, std::size_t maxTriangles);

}  // namespace unbolt::view
