#pragma once
// Convex pieces of a loaded mesh: convex components as they are, non-convex ones through HACD.
#include <filesystem>
#include <string>
#include <vector>

#include "core/ConvexPiece.h"

namespace unbolt {

struct DecompositionSettings {
    /// HACD concavity threshold, as a fraction of the component's largest extent (HACD works on
    /// normalised data; smaller keeps more detail and yields more pieces).
    double concavity = 0.002;
    int minClusters = 2;               ///< HACD's lower bound on the number of pieces
    int maxVerticesPerPiece = 100;     ///< HACD's vertex cap per convex hull
    /// A HACD hull that leaves the solid by more than this (fraction of the component's extent) is split
    /// until it does not: HACD alone fills bores with chords of merged clusters.
    double hullTolerance = 1e-3;
    /// Convexity test slack, as a fraction of the component's extent. assimp stores coordinates in single
    /// precision (relative error ~6e-8), so exact pieces read back from a file need some slack.
    double convexityTolerance = 1e-5;
    /// Cache folder for decompositions (keyed by mesh hash and settings). Empty: no cache.
    std::filesystem::path cacheDir;

    std::string key() const;
};

/// What became of one mesh.
struct PieceSet {
    std::vector<ConvexPiece> pieces;
    bool decomposed = false;  ///< at least one component went through HACD
    bool fromCache = false;
};

/// Splits `object` into connected components; each convex one is a piece, each non-convex one is
/// decomposed with HACD (cached). `where` names the file for errors.
PieceSet convexPieces(const Mesh& object, const DecompositionSettings& settings, const std::string& where);

/// HACD decomposition of one closed component (no cache).
std::vector<ConvexPiece> hacdDecompose(const Mesh& component, const DecompositionSettings& settings);

}  // namespace unbolt
