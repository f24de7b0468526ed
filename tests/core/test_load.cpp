// CAD-sized meshes: the bounding-box tree queries, the HACD rule, the pipe's wall at every
// tessellation, the cache (identical pieces, never a changed mesh), the load stages and the progress line.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "core/AssemblyFolder.h"
#include "core/Decomposition.h"
#include "core/LoadProgress.h"
#include "core/MeshIO.h"
#include "core/MeshQueries.h"
#include "core/TriangleChecker.h"
#include "tests/core/TestGeometry.h"

using namespace unbolt;
using unbolt::test::at;
using unbolt::test::motionValid;
namespace fs = std::filesystem;

namespace {

/// The rod (48-gon prism, circumradius 4, 60 long) in a 48-gon pipe (bore apothem 4.1, outside 8,
/// 200 long) whose walls are cut into `rings` bands of slivers.
fs::path writeRodInRingedPipe(const std::string& name, int rings) {
    const fs::path dir = test::freshDir(name);
    writeObj({prismMesh(4.0, 70.0, 130.0, 48)}, dir / "0.obj");
    writeObj({pipeMesh(4.1, 8.0, 200.0, 48, rings)}, dir / "1.obj");
    return dir;
}

/// Inside the pipe's solid (between the polygons, 0 < z < length), from the polygons' apothems.
bool insidePipe(const Eigen::Vector3d& p, double innerApothem, double outerRadius, double length, int segments) {
    if (p.z() <= 0 || p.z() >= length) return false;
    const double outerApothem = outerRadius * std::cos(M_PI / segments);
    bool insideInner = true, insideOuter = true;
    for (int i = 0; i < segments; ++i) {
        const double a = 2 * M_PI * (i + 0.5) / segments;  // facet normals lie between the vertices
        const double d = p.x() * std::cos(a) + p.y() * std::sin(a);
        insideInner = insideInner && d < innerApothem;
        insideOuter = insideOuter && d < outerApothem;
    }
    return insideOuter && !insideInner;
}

}  // namespace

TEST(Load, TreeQueriesMatchThePipesOwnGeometry) {
    const Mesh pipe = pipeMesh(4.1, 8.0, 200.0, 48, 30);  // 5,952 triangles
    const MeshQueries queries(pipe);
    std::mt19937_64 rng(18);
    std::uniform_real_distribution<double> xy(-9.0, 9.0), z(-5.0, 205.0);
    int inside = 0;
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
        const bool expected = insidePipe(p, 4.1, 8.0, 200.0, 48);
        ASSERT_EQ(queries.inside(p), expected) << p.transpose();
        inside += expected;
    }
    EXPECT_GT(inside, 300);
    // On the axis the nearest surface is a bore facet (apothem 4.1); beside a vertex of the outside, that vertex.
    EXPECT_NEAR(queries.surfaceDistance({0, 0, 100}), 4.1, 1e-9);
    EXPECT_NEAR(queries.surfaceDistance({20, 0, 100}), 12.0, 1e-9);
    EXPECT_NEAR(queries.surfaceDistance({0, 0, -3}), std::hypot(3.0, 4.1), 1e-9);  // the bore's bottom edge
}

TEST(Load, HacdIsSkippedForManyTrianglesOrSlivers) {
    DecompositionSettings settings;
    // The one-ring pipe: its 192 wall triangles of 384 are 200 long and about 0.5 wide.
    EXPECT_NEAR(sliverFraction(pipeMesh(4.1, 8.0, 200.0, 48), settings.sliverAspect), 0.5, 1e-12);
    EXPECT_NE(hacdSkipReason(pipeMesh(4.1, 8.0, 200.0, 48), settings).find("slivers"), std::string::npos);
    EXPECT_NE(hacdSkipReason(pipeMesh(3.0, 5.0, 10.0, 24, 40), settings).find("more than HACD's limit 2000"),
              std::string::npos);
    EXPECT_EQ(hacdSkipReason(pipeMesh(3.0, 5.0, 10.0, 24), settings), "");  // stubby: HACD is tried
    settings.hacdMaxTriangles = 100;
    EXPECT_NE(hacdSkipReason(pipeMesh(3.0, 5.0, 10.0, 24), settings), "");
}

TEST(Load, RingedPipeBlocksSidewaysMotionAtEveryTessellationUpTo10kTriangles) {
    // 384, 960, 2,496 and 9,792 triangles: every one keeps its wall, whatever represents it.
    for (int rings : {1, 4, 12, 50}) {
        SCOPED_TRACE("rings " + std::to_string(rings));
        const fs::path dir = writeRodInRingedPipe("load-pipe-" + std::to_string(rings), rings);
        LoadOptions options;
        options.cacheNextToMesh = false;
        auto scene = loadAssembly(dir, options);
        const Part& pipe = scene->parts[1];
        EXPECT_EQ(pipe.mesh.triangles.size(), static_cast<std::size_t>(48 * (4 * rings + 4)));
        EXPECT_EQ(pipe.report.exactPieces, 0u);
        EXPECT_EQ(pipe.report.skippedDecompositions, 1u);  // slivers (and, at 50 rings, the triangle count)
        EXPECT_EQ(pipe.report.surfacePieces, pipe.mesh.triangles.size());
        const ExtractionProblem p = makeProblem(scene);
        ASSERT_EQ(p.startStatus, StartStatus::Valid) << describe(p);
        const double clearance = 4.1 - 4.0 * std::cos(M_PI / 48);
        EXPECT_LE(p.tolerance, 0.1 * clearance) << describe(p);
        EXPECT_GE(p.tolerance, 0.05 * clearance) << describe(p);
        const TriangleChecker triangles(scene, p.tolerance);
        for (int k = 0; k < 16; ++k) {
            const double dz = -70.0 + 140.0 * k / 15.0;
            const double phi = 2 * M_PI * k / 16.0 + 0.1;
            const Pose from = at(0, 0, dz);
            const Pose to = at(0.5 * std::cos(phi), 0.5 * std::sin(phi), dz);
            EXPECT_TRUE(p.checker->isValid(from)) << k;
            EXPECT_FALSE(motionValid(p, from, to)) << "sideways move " << k << " went through the wall";
            EXPECT_FALSE(triangles.isValid(to)) << k;
        }
        EXPECT_TRUE(motionValid(p, at(0, 0, 0), at(0, 0, 20)));  // along the bore it slides
    }
}

TEST(Load, CacheGivesIdenticalPiecesAndNeverServesAChangedMesh) {
    // A HACD-decomposed pipe (stubby: HACD is tried) and a sliver pipe (surface pieces) in one folder.
    const fs::path dir = test::freshDir("load-cache");
    writeObj({prismMesh(2.9, -5.0, 15.0, 24)}, dir / "0.obj");
    writeObj({pipeMesh(3.0, 5.0, 10.0, 24), pipeMesh(3.0, 5.0, 10.0, 24, 30)}, dir / "1.obj");
    auto first = loadAssembly(dir);
    auto second = loadAssembly(dir);
    const auto& a = first->parts[1].pieces;
    const auto& b = second->parts[1].pieces;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].points.size(), b[i].points.size()) << i;
        for (std::size_t k = 0; k < a[i].points.size(); ++k) ASSERT_EQ(a[i].points[k], b[i].points[k]) << i;
    }
    EXPECT_EQ(first->derivedTolerance, second->derivedTolerance);
    EXPECT_EQ(first->toleranceRule, second->toleranceRule);
    // A wider bore: a new mesh, so new pieces and a new (larger) tolerance, never the cached ones.
    writeObj({pipeMesh(3.2, 5.0, 10.0, 24), pipeMesh(3.2, 5.0, 10.0, 24, 30)}, dir / "1.obj");
    auto changed = loadAssembly(dir);
    double widest = 0;
    for (const auto& piece : changed->parts[1].pieces)
        for (const auto& p : piece.points) widest = std::max(widest, 3.3 - std::hypot(p.x(), p.y()));
    EXPECT_LT(widest, 0.11);  // no piece point lies in the old bore (its vertices at radius 3.02)
    ASSERT_TRUE(changed->derivedTolerance && first->derivedTolerance);
    EXPECT_GT(*changed->derivedTolerance, 1.5 * *first->derivedTolerance);
    std::size_t files = 0, tolerances = 0;
    for (const auto& e : fs::directory_iterator(dir / ".unbolt-cache")) {
        files += e.path().extension() == ".pieces";
        tolerances += e.path().extension() == ".txt";
    }
    EXPECT_EQ(files, 4u);       // two components per mesh, two meshes
    EXPECT_EQ(tolerances, 2u);  // one derived tolerance per assembly
}

TEST(Load, EveryStageIsTimed) {
    const fs::path dir = writeRodInRingedPipe("load-stages", 2);
    LoadOptions options;
    options.cacheNextToMesh = false;
    auto scene = loadAssembly(dir, options);
    std::vector<std::string> names;
    for (const auto& stage : scene->loadStages) {
        names.push_back(stage.name);
        EXPECT_GE(stage.seconds, 0.0);
    }
    for (const char* wanted : {"read and repair 0.obj", "read and repair 1.obj", "tolerance", "pieces 0.obj",
                               "pieces 1.obj", "decomposition safety check"})
        EXPECT_NE(std::find(names.begin(), names.end(), wanted), names.end()) << wanted;
    EXPECT_EQ(scene->loadStages[1].triangles, scene->parts[1].mesh.triangles.size());
}

TEST(Load, ProgressLineNamesTheStageAndTrianglesOnlyAfterTheDelay) {
    testing::internal::CaptureStderr();
    {
        LoadProgress quiet(true, 10.0);
        quiet.stage("pieces 1.obj", 100608);
    }
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    testing::internal::CaptureStderr();
    {
        LoadProgress slow(true, 0.01);
        slow.stage("pieces 1.obj", 100608);
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    const std::string text = testing::internal::GetCapturedStderr();
    EXPECT_NE(text.find("loading: pieces 1.obj (100608 triangles)"), std::string::npos) << text;
    EXPECT_NE(text.find("loaded in"), std::string::npos) << text;
}
