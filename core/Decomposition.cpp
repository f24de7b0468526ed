#include "core/Decomposition.h"

#include <HACD/hacdHACD.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <random>
#include <iomanip>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "core/MeshQueries.h"

namespace unbolt {

std::string DecompositionSettings::key() const {
    std::ostringstream out;
    out << std::setprecision(17) << "hacd5;c=" << concavity << ";h=" << hullTolerance << ";k=" << minClusters
        << ";v=" << maxVerticesPerPiece << ";t=" << tolerance << ";d=" << coverageDensity << ";n=" << minCoverageSamples
        << "-" << maxCoverageSamples << ";skip=" << hacdMaxTriangles << "," << hacdMaxSliverFraction << ","
        << sliverAspect;
    return out.str();
}

namespace {

std::vector<Eigen::Vector3d> clusterPoints(const Mesh& mesh, const std::vector<int>& triangles) {
    std::vector<Eigen::Vector3d> pts;
    for (int t : triangles)
        for (int k : mesh.triangles[t]) pts.push_back(mesh.vertices[k]);
    return pts;
}

/// Largest distance by which the hull leaves the solid, probed at hull face centroids and along hull edges
/// (pulled slightly into the hull so faces lying on the mesh surface read as inside).
double hullExcess(const ConvexPiece& hull, const MeshQueries& queries, double pull) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : hull.points) centre += p;
    centre /= static_cast<double>(hull.points.size());
    double worst = 0.0;
    auto probe = [&](Eigen::Vector3d q) {
        const double d = (centre - q).norm();
        if (d > pull) q += (centre - q) * (pull / d);
        if (!queries.inside(q)) worst = std::max(worst, queries.surfaceDistance(q));
    };
    for (const auto& t : hull.triangles) {
        const auto &a = hull.points[t[0]], &b = hull.points[t[1]], &c = hull.points[t[2]];
        probe((a + b + c) / 3.0);
        for (double w : {0.25, 0.5, 0.75}) {
            probe(w * a + (1 - w) * b);
            probe(w * b + (1 - w) * c);
            probe(w * c + (1 - w) * a);
        }
    }
    return worst;
}

/// A cluster whose hull leaves the solid by more than `tolerance` is split in two by the plane through
/// its centroid normal to its longest principal axis, recursively (depth-limited).
void refineCluster(const Mesh& mesh, const MeshQueries& queries, const std::vector<int>& triangles, double tolerance,
                   int depth, std::vector<ConvexPiece>& out) {
    ConvexPiece hull = ConvexPiece::fromPoints(clusterPoints(mesh, triangles));
    // A flat cluster is left to its neighbours' hulls, and depth 12 stops the splitting: checkPieces then
    // decides whether the result covers the solid without leaving it; nothing is accepted unchecked.
    if (hull.points.size() < 4) return;
    constexpr int kMaxDepth = 12;
    if (triangles.size() < 2 || depth >= kMaxDepth || hullExcess(hull, queries, 0.25 * tolerance) <= tolerance) {
        out.push_back(std::move(hull));
        return;
    }
    std::vector<Eigen::Vector3d> centroids;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int t : triangles) {
        const auto& tri = mesh.triangles[t];
        centroids.push_back((mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0);
        mean += centroids.back();
    }
    mean /= static_cast<double>(triangles.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& c : centroids) cov += (c - mean) * (c - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d axis = eig.eigenvectors().col(2);
    std::vector<int> lo, hi;
    for (std::size_t i = 0; i < triangles.size(); ++i) (axis.dot(centroids[i] - mean) < 0 ? lo : hi).push_back(triangles[i]);
    if (lo.empty() || hi.empty()) {
        out.push_back(std::move(hull));
        return;
    }
    refineCluster(mesh, queries, lo, tolerance, depth + 1, out);
    refineCluster(mesh, queries, hi, tolerance, depth + 1, out);
}

}  // namespace

std::vector<ConvexPiece> hacdDecompose(const Mesh& component, const DecompositionSettings& settings) {
    std::vector<HACD::Vec3<HACD::Real>> points;
    std::vector<HACD::Vec3<long>> triangles;
    points.reserve(component.vertices.size());
    for (const auto& v : component.vertices) points.emplace_back(v.x(), v.y(), v.z());
    for (const auto& t : component.triangles) triangles.emplace_back(t[0], t[1], t[2]);

    HACD::HACD hacd;
    hacd.SetPoints(points.data());
    hacd.SetNPoints(points.size());
    hacd.SetTriangles(triangles.data());
    hacd.SetNTriangles(triangles.size());
    hacd.SetCompacityWeight(0.1);
    hacd.SetVolumeWeight(0.0);
    hacd.SetNClusters(static_cast<std::size_t>(settings.minClusters));
    hacd.SetNVerticesPerCH(static_cast<std::size_t>(settings.maxVerticesPerPiece));
    // HACD normalises the mesh to a box of side ScaleFactor; the concavity is measured there.
    const double scale = 1000.0;
    hacd.SetScaleFactor(scale);
    hacd.SetConcavity(settings.concavity * scale);
    hacd.SetAddExtraDistPoints(true);
    hacd.SetAddNeighboursDistPoints(false);
    hacd.SetAddFacesPoints(true);
    hacd.Compute();

    // Group triangles by HACD cluster, then refine every cluster whose hull bulges out of the solid.
    std::map<long, std::vector<int>> clusters;
    const long* partition = hacd.GetPartition();
    for (std::size_t t = 0; t < component.triangles.size(); ++t) clusters[partition[t]].push_back(static_cast<int>(t));
    const MeshQueries queries(component);
    const double tolerance =
        settings.tolerance > 0 ? settings.tolerance : settings.hullTolerance * component.bounds().largestExtent();
    std::vector<ConvexPiece> pieces;
    for (const auto& [id, triangles] : clusters) refineCluster(component, queries, triangles, tolerance, 0, pieces);
    return pieces;
}

namespace {

std::filesystem::path cacheFile(const Mesh& component, const DecompositionSettings& settings) {
    std::ostringstream name;
    name << std::hex << std::setw(16) << std::setfill('0') << component.hash() << "-" << std::setw(16)
         << std::hash<std::string>{}(settings.key()) << ".pieces";
    return settings.cacheDir / name.str();
}

/// The marker a cache file holds instead of pieces when the component is represented by its surface.
constexpr const char* kSurfaceMarker = "surface";

/// Reads a cache entry: the pieces, or `surface` set when the entry is the surface marker.
bool readCache(const std::filesystem::path& file, const std::string& key, std::vector<ConvexPiece>& out,
               bool& surface) {
    std::ifstream in(file);
    std::string header, kind;
    if (!in || !std::getline(in, header) || header != key || !std::getline(in, kind)) return false;
    surface = kind == kSurfaceMarker;
    if (surface) return true;
    std::size_t count = 0;
    std::istringstream first(kind);
    if (!(first >> count)) return false;
    std::vector<ConvexPiece> pieces(count);
    for (auto& piece : pieces) {
        std::size_t np = 0, nt = 0;
        if (!(in >> np >> nt) || np > 100000 || nt > 400000) return false;
        piece.points.resize(np);
        piece.triangles.resize(nt);
        for (auto& p : piece.points)
            if (!(in >> p.x() >> p.y() >> p.z())) return false;
        for (auto& t : piece.triangles)
            if (!(in >> t[0] >> t[1] >> t[2]) || t[0] < 0 || t[1] < 0 || t[2] < 0 ||
                static_cast<std::size_t>(std::max({t[0], t[1], t[2]})) >= np)
                return false;
    }
    out = std::move(pieces);
    return true;
}

void writeCache(const std::filesystem::path& file, const std::string& key, const std::vector<ConvexPiece>& pieces,
                bool surface) {
    std::ostringstream out;
    out << std::setprecision(17) << key << "\n";
    if (surface)
        out << kSurfaceMarker << "\n";
    else
        out << pieces.size() << "\n";
    for (const auto& piece : pieces) {
        if (surface) break;
        out << piece.points.size() << " " << piece.triangles.size() << "\n";
        for (const auto& p : piece.points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
        for (const auto& t : piece.triangles) out << t[0] << " " << t[1] << " " << t[2] << "\n";
    }
    try {
        writeFileAtomic(file, out.str());
    } catch (const InputError&) {
        // A read-only cache folder only costs time on the next load.
    }
}

}  // namespace

std::vector<ConvexPiece> surfacePieces(const Mesh& mesh) {
    std::vector<ConvexPiece> pieces;
    pieces.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles)
        pieces.push_back(ConvexPiece::fromTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
    return pieces;
}

std::string PieceCheck::describe() const {
    std::ostringstream out;
    out.precision(3);
    out << "excess " << maxExcess << (excessOk ? "" : " (too large)") << ", " << uncovered << " of " << samples
        << " interior samples uncovered, " << outside << " samples outside the solid, union/mesh volume "
        << (meshVolume > 0 ? unionVolume / meshVolume : 0.0);
    return out.str();
}

PieceCheck checkPieces(const Mesh& component, const std::vector<ConvexPiece>& pieces, double tolerance,
                       const DecompositionSettings& settings) {
    PieceCheck check;
    const MeshQueries queries(component);
    for (const auto& piece : pieces) {
        if (piece.flat()) continue;  // a triangle of the surface itself
        check.maxExcess = std::max(check.maxExcess, hullExcess(piece, queries, 0.25 * tolerance));
    }
    check.excessOk = check.maxExcess <= tolerance;
    check.meshVolume = std::abs(component.signedVolume());
    const Aabb box = component.bounds();
    const Eigen::Vector3d size = box.size();
    const double boxVolume = size.prod();
    const double extent = box.largestExtent();
    const double cell = extent / 10.0;
    const double wanted = settings.coverageDensity * check.meshVolume / std::max(cell * cell * cell, 1e-300);
    const auto target = static_cast<std::size_t>(
        std::clamp(wanted, static_cast<double>(settings.minCoverageSamples), static_cast<double>(settings.maxCoverageSamples)));
    // Box samples from a seed fixed by the mesh: inside the solid they must be covered; inside a piece but
    // outside the solid they must be within the tolerance of its surface.
    // Each piece's box, grown by the tolerance: a sample outside it is in no piece (contains' slack).
    std::vector<Aabb> boxes;
    boxes.reserve(pieces.size());
    for (const auto& piece : pieces) {
        Aabb b = piece.bounds();
        b.min.array() -= tolerance;
        b.max.array() += tolerance;
        boxes.push_back(b);
    }
    std::mt19937_64 rng(component.hash());
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::size_t drawn = 0, inUnion = 0;
    const std::size_t maxDraws = 50 * target;
    while (check.samples < target && drawn < maxDraws) {
        ++drawn;
        const Eigen::Vector3d p = box.min + Eigen::Vector3d(u01(rng), u01(rng), u01(rng)).cwiseProduct(size);
        const bool inSolid = queries.inside(p);
        bool inPiece = false;
        for (std::size_t i = 0; i < pieces.size() && !inPiece; ++i)
            inPiece = (p.array() >= boxes[i].min.array()).all() && (p.array() <= boxes[i].max.array()).all() &&
                      pieces[i].contains(p, tolerance);
        inUnion += inPiece;
        if (inSolid) {
            ++check.samples;
            check.uncovered += !inPiece;
        } else if (inPiece && queries.surfaceDistance(p) > tolerance) {
            ++check.outside;
        }
    }
    check.unionVolume = drawn > 0 ? boxVolume * static_cast<double>(inUnion) / static_cast<double>(drawn) : 0.0;
    return check;
}

double sliverFraction(const Mesh& mesh, double aspect) {
    if (mesh.triangles.empty()) return 0.0;
    std::size_t slivers = 0;
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
        const double area2 = (b - a).cross(c - a).norm();  // twice the area = longest edge x its altitude
        // longest / altitude = longest^2 / (2 area)
        if (longest2 > aspect * area2) ++slivers;
    }
    return static_cast<double>(slivers) / static_cast<double>(mesh.triangles.size());
}

std::string hacdSkipReason(const Mesh& component, const DecompositionSettings& settings) {
    std::ostringstream why;
    why.precision(3);
    const std::size_t n = component.triangles.size();
    if (n > static_cast<std::size_t>(settings.hacdMaxTriangles)) {
        why << n << " triangles, more than HACD's limit " << settings.hacdMaxTriangles;
        return why.str();
    }
    const double slivers = sliverFraction(component, settings.sliverAspect);
    if (slivers > settings.hacdMaxSliverFraction)
        why << 100.0 * slivers << " % slivers (longest edge over altitude > " << settings.sliverAspect
            << "), more than HACD's limit " << 100.0 * settings.hacdMaxSliverFraction << " %";
    return why.str();
}

PieceSet convexPieces(const Mesh& object, const DecompositionSettings& settings) {
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    PieceSet result;
    for (const Mesh& component : connectedComponents(object)) {
        const double extent = component.bounds().largestExtent();
        if (!isClosed(component)) {
            // An open shell has no inside: its surface is what a part must not cross.
            const auto pieces = surfacePieces(component);
            result.surfacePieces += pieces.size();
            ++result.openComponents;
            result.pieces.insert(result.pieces.end(), pieces.begin(), pieces.end());
            continue;
        }
        if (isConvex(component, settings.convexityTolerance * extent)) {
            result.pieces.push_back(ConvexPiece::fromMesh(component));
            ++result.exactPieces;
            continue;
        }
        std::vector<ConvexPiece> pieces;
        bool surface = false;
        const bool cached = !settings.cacheDir.empty() &&
                            readCache(cacheFile(component, settings), settings.key(), pieces, surface);
        const std::string skip = hacdSkipReason(component, settings);
        if (cached) {
            result.fromCache = true;
            if (surface && !skip.empty()) {
                ++result.skippedHacd;
                result.notes.push_back("a non-convex component of " + std::to_string(component.triangles.size()) +
                                       " triangles: HACD skipped (" + skip + "); using its triangles as surface pieces");
            }
        } else if (!skip.empty()) {
            surface = true;
            ++result.skippedHacd;
            result.notes.push_back("a non-convex component of " + std::to_string(component.triangles.size()) +
                                   " triangles: HACD skipped (" + skip + "); using its triangles as surface pieces");
        } else {
            const double tolerance = settings.tolerance > 0 ? settings.tolerance : settings.hullTolerance * extent;
            auto t0 = Clock::now();
            pieces = hacdDecompose(component, settings);
            result.hacdSeconds += since(t0);
            t0 = Clock::now();
            const PieceCheck check = checkPieces(component, pieces, tolerance, settings);
            result.checkSeconds += since(t0);
            if (pieces.empty() || !check.passed()) {
                std::ostringstream note;
                note << "a non-convex component of " << component.triangles.size() << " triangles: its HACD "
                     << "decomposition (" << pieces.size() << " pieces) failed the check (" << check.describe()
                     << "); using its " << component.triangles.size() << " triangles as surface pieces";
                result.notes.push_back(note.str());
                surface = true;
            }
        }
        if (!cached && !settings.cacheDir.empty()) {
            std::error_code ec;
            std::filesystem::create_directories(settings.cacheDir, ec);
            writeCache(cacheFile(component, settings), settings.key(), pieces, surface);
        }
        if (surface) {
            pieces = surfacePieces(component);
            result.surfacePieces += pieces.size();
            if (skip.empty()) ++result.rejected;
        } else {
            result.hacdPieces += pieces.size();
            result.decomposed = true;
        }
        result.pieces.insert(result.pieces.end(), pieces.begin(), pieces.end());
    }
    return result;
}

}  // namespace unbolt
