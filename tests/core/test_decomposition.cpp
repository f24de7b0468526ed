#include <gtest/gtest.h>

#include <sstream>

#include "core/AssemblyFolder.h"
#include "core/Errors.h"
#include "core/MeshIO.h"
#include "core/Problem.h"
#include "tests/core/TestGeometry.h"

using unbolt::test::at;
using namespace unbolt;
namespace fs = std::filesystem;

namespace {
// A peg (circumradius 2.9) through a pipe (one watertight non-convex shell, bore apothem 3).
fs::path writePegInPipe(const std::string& name) {
    const fs::path dir = test::freshDir(name);
    writeObj({test::prismMesh(2.9, -5, 15, 24)}, dir / "0.obj");
    writeObj({test::pipeMesh(3.0, 5.0, 10.0, 24)}, dir / "1.obj");
    return dir;
}
}  // namespace

TEST(Decomposition, PipeKeepsItsBoreOpen) {
    const fs::path dir = writePegInPipe("pipe");
    auto scene = loadAssembly(dir);
    const Part& pipe = scene->parts[1];
    // Verified HACD pieces, or (when HACD's pieces leave gaps, as they do here) the pipe's own triangles.
    EXPECT_EQ(pipe.report.exactPieces, 0u);
    EXPECT_EQ(pipe.report.hacdPieces + pipe.report.surfacePieces, pipe.pieces.size());
    EXPECT_GT(pipe.pieces.size(), 2u);
    EXPECT_FALSE(scene->parts[0].decomposed);  // the peg is convex
    ExtractionProblem p = makeProblem(scene);
    EXPECT_EQ(p.startStatus, StartStatus::Valid) << describe(p);
    EXPECT_TRUE(p.checker->isValid(at(0, 0, 3)));     // slides along the bore
    EXPECT_TRUE(p.checker->isValid(at(0.05, 0, -2)));  // within the 0.1 clearance
    EXPECT_FALSE(p.checker->isValid(at(0.5, 0, 0)));   // the wall is still there
    EXPECT_FALSE(p.checker->isValid(at(0, -0.5, 5)));
}

TEST(Decomposition, CacheIsWrittenAndReused) {
    const fs::path dir = writePegInPipe("pipe-cache");
    auto first = loadAssembly(dir);
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir / ".unbolt-cache")) files += e.path().extension() == ".pieces";
    EXPECT_EQ(files, 1u);
    auto second = loadAssembly(dir);
    ASSERT_EQ(second->parts[1].pieces.size(), first->parts[1].pieces.size());
    for (std::size_t i = 0; i < first->parts[1].pieces.size(); ++i)
        EXPECT_LT((second->parts[1].pieces[i].bounds().min - first->parts[1].pieces[i].bounds().min).norm(), 1e-12);
    // Other settings are another cache entry.
    LoadOptions coarse;
    coarse.decomposition.concavity = 0.01;
    loadAssembly(dir, coarse);
    files = 0;
    for (const auto& e : fs::directory_iterator(dir / ".unbolt-cache")) files += e.path().extension() == ".pieces";
    EXPECT_EQ(files, 2u);
}

TEST(Decomposition, ADecompositionThatFillsTheBoreIsRejectedAndReplacedBySurfacePieces) {
    const fs::path dir = writePegInPipe("pipe-closed");
    LoadOptions crude;
    crude.decomposition.minClusters = 1;
    crude.decomposition.concavity = 100.0;     // HACD merges everything into one hull: the bore is filled
    crude.decomposition.hullTolerance = 10.0;  // and no refinement is allowed to split it again
    crude.cacheNextToMesh = false;
    auto scene = loadAssembly(dir, crude);
    const Part& pipe = scene->parts[1];
    // The check saw the hull leave the solid: the pipe is its triangles, never the filled hull.
    EXPECT_EQ(pipe.report.rejectedDecompositions, 1u);
    EXPECT_EQ(pipe.report.surfacePieces, pipe.mesh.triangles.size());
    ASSERT_EQ(pipe.report.notes.size(), 1u);
    EXPECT_NE(pipe.report.notes[0].find("failed the check"), std::string::npos) << pipe.report.notes[0];
    ExtractionProblem p = makeProblem(scene);
    EXPECT_EQ(p.startStatus, StartStatus::Valid) << describe(p);
    EXPECT_TRUE(p.checker->isValid(at(0, 0, 3)));
    EXPECT_FALSE(p.checker->isValid(at(0.5, 0, 0)));
}
