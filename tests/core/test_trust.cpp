// Trustworthy geometry: user meshes are repaired, decompositions are checked both ways (or replaced by
// exact surface pieces), the verdict stands on the original triangles, and the default tolerance cannot
// open the passage.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include <cmath>

#include "core/AssemblyFolder.h"
#include "core/Decomposition.h"
#include "core/MeshIO.h"
#include "core/PathCheck.h"
#include "core/Problem.h"
#include "core/ToleranceRule.h"
#include "core/TriangleChecker.h"
#include "tests/core/TestGeometry.h"

using namespace unbolt;
using unbolt::test::at;
using unbolt::test::motionValid;
namespace fs = std::filesystem;

namespace {

Mesh scaled(Mesh m, double f) {
    for (auto& v : m.vertices) v *= f;
    return m;
}

/// Every face twice: once as given, once in the other winding (what double-sided exporters write).
Mesh doubleSided(const Mesh& m) {
    Mesh out = m;
    for (const auto& t : m.triangles) out.triangles.push_back({t[0], t[2], t[1]});
    return out;
}

/// The pipe: a 60 mm rod (48-gon prism, circumradius 4) in a 200 mm pipe (one closed non-convex
/// 48-gon shell, bore apothem 4.1, outside 8), written as an assembly folder scaled by `unit`.
fs::path writeRodInPipe(const std::string& name, double unit) {
    const fs::path dir = test::freshDir(name);
    writeObj({scaled(test::prismMesh(4.0, 70.0, 130.0, 48), unit)}, dir / "0.obj");
    writeObj({scaled(test::pipeMesh(4.1, 8.0, 200.0, 48), unit)}, dir / "1.obj");
    return dir;
}

/// A closed channel along x around a 4 mm cube, `c` of play on every side, as boxes (unit: scale factor).
std::shared_ptr<Scene> cubeInChannel(double c, double unit) {
    auto scene = std::make_shared<Scene>();
    scene->name = "channel";
    Part cube = test::boxPart("0.obj", Eigen::Vector3d(0, 0, 0) * unit, Eigen::Vector3d(4, 4, 4) * unit);
    scene->parts.push_back(cube);
    const double lo = -c, hi = 4 + c, t = 2.0;
    Part channel;
    channel.name = "1.obj";
    auto add = [&](Eigen::Vector3d a, Eigen::Vector3d b) {
        const Mesh m = test::boxMesh(a * unit, b * unit);
        channel.mesh.append(m);
        channel.pieces.push_back(ConvexPiece::fromMesh(m));
    };
    add({-26, lo - t, lo - t}, {30, hi + t, lo});  // floor
    add({-26, lo - t, hi}, {30, hi + t, hi + t});  // roof
    add({-26, lo - t, lo}, {30, lo, hi});          // side walls
    add({-26, hi, lo}, {30, hi + t, hi});
    scene->parts.push_back(channel);
    return scene;
}

}  // namespace

TEST(Trust, SingleShellPipeBlocksEverySidewaysMoveInMillimetresAndMetres) {
    for (double unit : {1.0, 1e-3}) {
        SCOPED_TRACE(unit == 1.0 ? "mm" : "m");
        const fs::path dir = writeRodInPipe(unit == 1.0 ? "trust-pipe-mm" : "trust-pipe-m", unit);
        LoadOptions options;
        options.cacheNextToMesh = false;
        auto scene = loadAssembly(dir, options);
        const Part& pipe = scene->parts[1];
        // However the pipe is represented, the wall is there: its pieces pass the check or are the triangles.
        EXPECT_EQ(pipe.report.exactPieces, 0u);
        EXPECT_GT(pipe.report.hacdPieces + pipe.report.surfacePieces, 0u);
        const ExtractionProblem p = makeProblem(scene);
        ASSERT_EQ(p.startStatus, StartStatus::Valid) << describe(p);
        // The true clearance: a rod vertex (radius 4) against a bore face (apothem 4.1), half a facet off.
        const double clearance = (4.1 - 4.0 * std::cos(M_PI / 48)) * unit;
        EXPECT_LE(p.tolerance, 0.1 * clearance) << describe(p);
        EXPECT_GE(p.tolerance, 0.05 * clearance) << describe(p);
        const TriangleChecker triangles(scene, p.tolerance);
        for (int k = 0; k < 50; ++k) {
            const double dz = (-70.0 + 140.0 * k / 49.0) * unit;
            const double phi = 2 * M_PI * k / 50.0 + 0.1;
            const Pose from = at(0, 0, dz);
            const Pose to = at(0.5 * unit * std::cos(phi), 0.5 * unit * std::sin(phi), dz);
            EXPECT_TRUE(p.checker->isValid(from)) << k;
            EXPECT_FALSE(motionValid(p, from, to)) << "sideways move " << k << " went through the wall";
            EXPECT_FALSE(triangles.isValid(to)) << k;
        }
        // Along the bore it slides.
        EXPECT_TRUE(motionValid(p, at(0, 0, 0), at(0, 0, 20 * unit)));
    }
}

TEST(Trust, DoubleSidedMeshLoadsToTheSamePiecesAsSingleSided) {
    const Mesh peg = test::prismMesh(2.9, -5, 15, 24);
    const Mesh pipe = test::pipeMesh(3.0, 5.0, 10.0, 24);
    const Mesh box = test::boxMesh({-9, -9, -3}, {9, 9, -1});
    const fs::path single = test::freshDir("trust-single"), twice = test::freshDir("trust-double");
    writeObj({peg}, single / "0.obj");
    writeObj({pipe, box}, single / "1.obj");
    writeObj({doubleSided(peg)}, twice / "0.obj");
    writeObj({doubleSided(pipe), doubleSided(box)}, twice / "1.obj");
    LoadOptions options;
    options.cacheNextToMesh = false;
    auto a = loadAssembly(single, options);
    auto b = loadAssembly(twice, options);
    for (std::size_t i = 0; i < 2; ++i) {
        ASSERT_EQ(a->parts[i].pieces.size(), b->parts[i].pieces.size()) << i;
        for (std::size_t k = 0; k < a->parts[i].pieces.size(); ++k) {
            const Aabb pa = a->parts[i].pieces[k].bounds(), pb = b->parts[i].pieces[k].bounds();
            EXPECT_LT((pa.min - pb.min).norm() + (pa.max - pb.max).norm(), 1e-9) << i << " " << k;
        }
        EXPECT_EQ(b->parts[i].report.repair.duplicateFaces, a->parts[i].mesh.triangles.size()) << i;
        EXPECT_EQ(a->parts[i].report.repair.duplicateFaces, 0u);
        EXPECT_EQ(b->parts[i].report.repair.openComponents, 0u);
    }
    EXPECT_NEAR(a->parts[1].mesh.signedVolume(), b->parts[1].mesh.signedVolume(), 1e-9);
    EXPECT_GT(b->parts[1].mesh.signedVolume(), 0.0);  // oriented outward
}

TEST(Trust, InsideOutAndInconsistentWindingsAreRepairedOutward) {
    Mesh box = test::boxMesh({0, 0, 0}, {1, 2, 3});
    for (auto& t : box.triangles) std::swap(t[1], t[2]);  // inside out
    std::swap(box.triangles[3][0], box.triangles[3][1]);  // and one face the other way round again
    MeshRepair report;
    const Mesh fixed = repairMesh(box, &report);
    EXPECT_NEAR(fixed.signedVolume(), 6.0, 1e-12);
    EXPECT_GT(report.flippedFaces, 0u);
    EXPECT_EQ(report.closedComponents, 1u);
    EXPECT_EQ(countOpenEdges(fixed), 0u);
}

TEST(Trust, OpenShellsLoadAsSurfacePiecesAndStopAPartCrossingTheirWall) {
    // An open-top box (cup: its top face missing) and a hemisphere shell, each around a small cube.
    Mesh cup = test::boxMesh({-3, -3, -3}, {3, 3, 3});
    cup.triangles.erase(cup.triangles.begin() + 2, cup.triangles.begin() + 4);  // one face (two triangles)
    Mesh hemisphere;
    const int n = 24, m = 8;
    for (int j = 0; j <= m; ++j)
        for (int i = 0; i < n; ++i) {
            const double th = 0.5 * M_PI * j / m, ph = 2 * M_PI * i / n;
            hemisphere.vertices.emplace_back(4 * std::cos(th) * std::cos(ph), 4 * std::cos(th) * std::sin(ph),
                                             -4 * std::sin(th));
        }
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * n + i, b = j * n + (i + 1) % n, c = (j + 1) * n + i, d = (j + 1) * n + (i + 1) % n;
            hemisphere.triangles.push_back({a, b, d});
            hemisphere.triangles.push_back({a, d, c});
        }
    int k = 0;
    for (const Mesh& shell : {cup, hemisphere}) {
        const double up = k == 0 ? 4.5 : 1.9;  // out of the open top, inside the translation bounds
        SCOPED_TRACE(k == 0 ? "cup" : "hemisphere");
        const fs::path dir = test::freshDir("trust-open-" + std::to_string(k++));
        writeObj({test::boxMesh({-1, -1, -1}, {1, 1, 1})}, dir / "0.obj");
        writeObj({shell}, dir / "1.obj");
        LoadOptions options;
        options.cacheNextToMesh = false;
        auto scene = loadAssembly(dir, options);
        const Part& part = scene->parts[1];
        EXPECT_EQ(part.report.repair.openComponents, 1u);
        EXPECT_EQ(part.report.surfacePieces, part.mesh.triangles.size());
        EXPECT_EQ(part.pieces.size(), part.mesh.triangles.size());
        const ExtractionProblem p = makeProblem(scene);
        ASSERT_EQ(p.startStatus, StartStatus::Valid) << describe(p);
        EXPECT_FALSE(motionValid(p, at(0, 0, 0), at(6, 0, 0)));   // through the side wall
        EXPECT_FALSE(motionValid(p, at(0, 0, 0), at(0, 0, -6)));  // through the bottom
        EXPECT_TRUE(motionValid(p, at(0, 0, 0), at(0, 0, up)));  // out of the open top
    }
}

TEST(Trust, ARemovedPieceFailsTheCoverageCheckAndAPathThroughItFailsTheTriangleCheck) {
    // An L-shaped solid (two boxes, one closed non-convex shell as the user would export it).
    Mesh lshape;
    lshape.vertices = {{0, 0, 0}, {6, 0, 0}, {6, 2, 0}, {2, 2, 0}, {2, 6, 0}, {0, 6, 0},
                       {0, 0, 2}, {6, 0, 2}, {6, 2, 2}, {2, 2, 2}, {2, 6, 2}, {0, 6, 2}};
    lshape.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 5, 4}, {0, 4, 3},        // bottom (-z)
                        {6, 7, 8}, {6, 8, 9}, {6, 9, 10}, {6, 10, 11},     // top (+z)
                        {0, 1, 7}, {0, 7, 6}, {1, 2, 8}, {1, 8, 7}, {2, 3, 9}, {2, 9, 8},
                        {3, 4, 10}, {3, 10, 9}, {4, 5, 11}, {4, 11, 10}, {5, 0, 6}, {5, 6, 11}};
    ASSERT_EQ(countOpenEdges(lshape), 0u);
    ASSERT_GT(lshape.signedVolume(), 0.0);
    const ConvexPiece a = ConvexPiece::fromMesh(test::boxMesh({0, 0, 0}, {6, 2, 2}));
    const ConvexPiece b = ConvexPiece::fromMesh(test::boxMesh({0, 2, 0}, {2, 6, 2}));
    DecompositionSettings settings;
    const PieceCheck whole = checkPieces(lshape, {a, b}, 1e-3, settings);
    EXPECT_TRUE(whole.passed()) << whole.describe();
    EXPECT_NEAR(whole.unionVolume / whole.meshVolume, 1.0, 0.1);
    const PieceCheck missing = checkPieces(lshape, {a}, 1e-3, settings);
    EXPECT_FALSE(missing.passed()) << missing.describe();
    EXPECT_GT(missing.uncovered, missing.samples / 5);
    const PieceCheck bulging = checkPieces(lshape, {ConvexPiece::fromMesh(test::boxMesh({0, 0, 0}, {6, 6, 2}))}, 1e-3, settings);
    EXPECT_FALSE(bulging.passed()) << bulging.describe();

    // A cube beside the L's arm: its pieces lack the arm (b), its triangles have it.
    auto scene = std::make_shared<Scene>();
    scene->parts.push_back(test::boxPart("cube", {3, 3, 0.5}, {4, 4, 1.5}));
    Part fixed;
    fixed.name = "L";
    fixed.mesh = lshape;
    fixed.pieces = {a};
    scene->parts.push_back(fixed);
    scene->penetrationTolerance = 1e-3;
    const ExtractionProblem p = makeProblem(scene);
    ASSERT_EQ(p.startStatus, StartStatus::Valid);
    const std::vector<Pose> throughTheArm = {at(0, 0, 0), at(-4, 0, 0), at(-4, 0, 20)};
    const PathCheckResult pieces = checkPath(p, throughTheArm);
    EXPECT_TRUE(pieces.valid);
    EXPECT_TRUE(pieces.endsInGoal);
    const PathCheckResult tri = checkPathOnTriangles(p, throughTheArm);
    EXPECT_FALSE(tri.valid);
    EXPECT_EQ(tri.firstInvalidSegment, 0);
    EXPECT_GT(tri.maxDepth, 0.1);
    // Around the arm instead: both hold.
    const std::vector<Pose> around = {at(0, 0, 0), at(0, 0, 20)};
    EXPECT_TRUE(checkPath(p, around).valid);
    EXPECT_TRUE(checkPathOnTriangles(p, around).valid);
}

TEST(Trust, DefaultToleranceIsAtMostATenthOfTheClearanceInMillimetresAndMetres) {
    for (double c : {0.01, 0.1, 1.0})
        for (double unit : {1.0, 1e-3}) {
            SCOPED_TRACE("c = " + std::to_string(c) + (unit == 1.0 ? " mm" : " m"));
            auto scene = cubeInChannel(c, unit);
            const DerivedTolerance d = deriveTolerance(*scene);
            EXPECT_LE(d.tolerance, 0.1 * c * unit) << d.rule;
            EXPECT_GE(d.tolerance, 0.02 * c * unit) << d.rule;  // derived from the clearance, not a floor
            EXPECT_NEAR(d.clearance, c * unit, 0.05 * c * unit) << d.rule;
        }
}

TEST(Trust, DefaultToleranceIgnoresWhereThePartRests) {
    // The same channel with the cube resting on the floor and a side wall: the play is unchanged.
    auto scene = cubeInChannel(0.1, 1.0);
    for (auto& v : scene->parts[0].mesh.vertices) v += Eigen::Vector3d(0, -0.1, -0.1);
    for (auto& piece : scene->parts[0].pieces)
        for (auto& v : piece.points) v += Eigen::Vector3d(0, -0.1, -0.1);
    const DerivedTolerance d = deriveTolerance(*scene);
    EXPECT_LE(d.tolerance, 0.01) << d.rule;
    EXPECT_GE(d.tolerance, 0.002) << d.rule;
}

TEST(Trust, TrianglePairDepthMeasuresHowFarTheTrianglesReachIntoEachOther) {
    using Tri = std::array<Eigen::Vector3d, 3>;
    // A big wall triangle in z = 0 (outward +z) and a vertical triangle poking 0.3 below it.
    const Tri wall{Eigen::Vector3d(-10, -10, 0), Eigen::Vector3d(10, -10, 0), Eigen::Vector3d(0, 10, 0)};
    const Tri poke{Eigen::Vector3d(-1, 0, -0.3), Eigen::Vector3d(1, 0, -0.3), Eigen::Vector3d(0, 0, 2)};
    EXPECT_NEAR(trianglePairDepth(poke, true, wall, true), 0.3, 1e-12);
    const Tri clear{Eigen::Vector3d(-1, 0, 0.3), Eigen::Vector3d(1, 0, 0.3), Eigen::Vector3d(0, 0, 2)};
    EXPECT_NEAR(trianglePairDepth(clear, true, wall, true), 0.0, 1e-12);
    // An open wall: either side counts, the smaller reach (0.3 below, 2 above).
    EXPECT_NEAR(trianglePairDepth(poke, true, wall, false), 0.3, 1e-12);
}

TEST(Trust, OpenComponentsAreCountedOnceTheWayThePiecesTakeThem) {
    // Two open-top cups touching at one corner: two components across edges, one through the shared vertex (as
    // connectedComponents and so the pieces take them). The repair line, the load's warning and the pieces must
    // give the same count.
    Mesh cups = test::boxMesh({0, 0, 0}, {1, 1, 1});
    cups.triangles.erase(cups.triangles.begin() + 2, cups.triangles.begin() + 4);  // one face (two triangles)
    const Mesh one = cups;
    for (const auto& v : one.vertices) cups.vertices.push_back(v + Eigen::Vector3d(1, 1, 1));
    for (const auto& t : one.triangles) {
        std::array<int, 3> u = t;
        for (int& i : u) i += static_cast<int>(one.vertices.size());
        cups.triangles.push_back(u);
    }
    MeshRepair report;
    const Mesh repaired = repairMesh(cups, &report);  // welds the shared corner
    ASSERT_EQ(connectedComponents(repaired).size(), 1u);
    const PieceSet set = convexPieces(repaired, DecompositionSettings{});
    EXPECT_EQ(set.openComponents, 1u);
    EXPECT_EQ(report.openComponents, set.openComponents);
    EXPECT_EQ(report.closedComponents, 0u);
    EXPECT_EQ(report.openEdges, countOpenEdges(repaired));
    EXPECT_NE(report.summary().find("1 open component left (8 open edges)"), std::string::npos) << report.summary();
    EXPECT_NE(report.summary().find(report.openComponentsText()), std::string::npos);
    // A closed box beside them is counted closed.
    Mesh both = repaired;
    const Mesh box = test::boxMesh({5, 5, 5}, {6, 6, 6});
    both.append(box);
    MeshRepair two;
    repairMesh(both, &two);
    EXPECT_EQ(two.openComponents, 1u);
    EXPECT_EQ(two.closedComponents, 1u);
}
