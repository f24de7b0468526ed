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
    /// The penetration tolerance the plan uses (absolute, scene units; > 0). Every decomposition is checked
    /// with it: no piece may leave the solid by more, and every interior sample must lie in a piece
    /// (within it). Unset (0): hullTolerance x extent.
    double tolerance = 0.0;
    /// Interior samples of the coverage check: this many per (component extent / 10)^3, at least
    /// minCoverageSamples, at most maxCoverageSamples (a fixed seed per mesh: the check is repeatable).
    double coverageDensity = 1.0;
    int minCoverageSamples = 1000;
    int maxCoverageSamples = 20000;
    /// When HACD cannot pay, a non-convex component goes straight to its exact surface pieces (one flat piece
    /// per triangle, no check needed): HACD's cost grows about quadratically with the triangles (17.7 s at
    /// 10k), and on CAD slivers its hulls fail the check anyway. The rule: HACD runs only on a component of at
    /// most hacdMaxTriangles triangles of which at most hacdMaxSliverFraction are slivers (longest edge over
    /// the altitude on it above sliverAspect).
    int hacdMaxTriangles = 2000;
    double hacdMaxSliverFraction = 0.25;
    double sliverAspect = 10.0;
    /// Cache folder for decompositions (keyed by mesh hash and settings). Empty: no cache.
    std::filesystem::path cacheDir;

    std::string key() const;
};

/// The check of one decomposition against its solid, both ways.
struct PieceCheck {
    double maxExcess = 0.0;          ///< largest distance by which a piece leaves the solid (probed)
    std::size_t samples = 0;         ///< interior sample points (ray parity on the triangles)
    std::size_t uncovered = 0;       ///< interior samples inside no piece
    std::size_t outside = 0;         ///< box samples inside a piece but outside the solid by more than the tolerance
    double meshVolume = 0.0;         ///< exact (divergence theorem)
    double unionVolume = 0.0;        ///< the pieces' union, estimated from the same box samples
    bool passed() const { return uncovered == 0 && outside == 0 && excessOk; }
    bool excessOk = true;
    std::string describe() const;
};

/// Checks `pieces` against the closed, outward `component`: no piece leaves it by more than `tolerance`
/// (probes on every hull face and edge, and box samples), and seeded interior samples each lie in some
/// piece (within `tolerance`).
PieceCheck checkPieces(const Mesh& component, const std::vector<ConvexPiece>& pieces, double tolerance,
                       const DecompositionSettings& settings);

/// What became of one mesh.
struct PieceSet {
    std::vector<ConvexPiece> pieces;
    bool decomposed = false;  ///< at least one component's verified HACD pieces are used
    bool fromCache = false;
    std::size_t exactPieces = 0, hacdPieces = 0, surfacePieces = 0, rejected = 0, openComponents = 0;
    std::size_t skippedHacd = 0;     ///< non-convex components sent straight to surface pieces (the HACD rule)
    std::vector<std::string> notes;  ///< why a decomposition was rejected or skipped
    double hacdSeconds = 0.0;        ///< HACD and refinement
    double checkSeconds = 0.0;       ///< checkPieces
};

/// Fraction of the triangles of `mesh` that are slivers: longest edge / altitude onto it > `aspect`.
double sliverFraction(const Mesh& mesh, double aspect);

/// Why HACD is not run on the closed non-convex `component` (empty: it is run), by the rule of
/// DecompositionSettings::hacdMaxTriangles / hacdMaxSliverFraction.
std::string hacdSkipReason(const Mesh& component, const DecompositionSettings& settings);

/// Splits `object` (repaired, see repairMesh) into connected components. A convex closed one is one piece;
/// an open one becomes surface pieces (one flat piece per triangle); a non-convex closed one is decomposed
/// with HACD and refined, then checked (checkPieces); a decomposition that fails is replaced by the
/// component's surface pieces, never accepted quietly (PieceSet::notes says why); a component HACD cannot pay
/// for (hacdSkipReason) becomes its surface pieces directly. Results are cached (written atomically; a
/// surface result is stored as a marker, its pieces rebuilt from the triangles).
PieceSet convexPieces(const Mesh& object, const DecompositionSettings& settings);

/// One flat piece per triangle of `mesh`.
std::vector<ConvexPiece> surfacePieces(const Mesh& mesh);

/// HACD decomposition of one closed component (no cache).
std::vector<ConvexPiece> hacdDecompose(const Mesh& component, const DecompositionSettings& settings);

}  // namespace unbolt
