#include <gtest/gtest.h>

#include <cmath>

#include "assets/PegInBore.h"
#include "assets/Primitives.h"
#include "core/CollisionChecker.h"
#include "core/Errors.h"
#include "core/Mesh.h"
#include "core/Problem.h"

using namespace unbolt;
using namespace unbolt::assets;

namespace {

void expectClosedConvex(const Mesh& m, double expectedVolume, double tol) {
    EXPECT_EQ(countOpenEdges(m), 0u);
    EXPECT_TRUE(isConvex(m, 1e-9));
    EXPECT_NEAR(m.signedVolume(), expectedVolume, tol);
}

}  // namespace

TEST(Primitives, BoxIsClosedConvexWithRightVolume) {
    Mesh m = Polytope::box(Vec3(-1, -2, -3), Vec3(1, 2, 3)).toMesh();
    EXPECT_EQ(m.vertices.size(), 8u);
    EXPECT_EQ(m.triangles.size(), 12u);
    expectClosedConvex(m, 48.0, 1e-9);
}

TEST(Primitives, RegularPolygonApothemAndCircumradius) {
    const Polygon2 in = regularPolygon(6, 5.0, RadiusKind::Inscribed);
    const Polygon2 out = regularPolygon(6, 5.0, RadiusKind::Circumscribed);
    EXPECT_NEAR(in[0].norm(), 5.0 / std::cos(kPi / 6), 1e-12);
    EXPECT_NEAR(out[0].norm(), 5.0, 1e-12);
    // Flat normal at phase 0: the first edge is the vertical line x = apothem.
    EXPECT_NEAR(in[0].x(), 5.0, 1e-12);
    EXPECT_NEAR(in[1].x(), 5.0, 1e-12);
    EXPECT_GT(area(in), 0.0);
}

TEST(Primitives, ClipAndSubtract) {
    const Polygon2 sq = rectangle(Vec2(0, 0), Vec2(2, 2));
    const Polygon2 half = clipHalfPlane(sq, Vec2(1, 0), 1.0);
    EXPECT_NEAR(area(half), 2.0, 1e-12);
    const auto parts = subtract(sq, rectangle(Vec2(0.5, 0.5), Vec2(1.5, 3)));
    double a = 0;
    for (const auto& p : parts) a += area(p);
    EXPECT_NEAR(a, 4.0 - 1.5, 1e-12);
    // A polygon disjoint from the cut comes back whole.
    EXPECT_EQ(subtract(sq, rectangle(Vec2(5, 5), Vec2(6, 6))).size(), 1u);
}

TEST(Primitives, PlateWithHolesCoversThePlateExactly) {
    const Polygon2 outer = rectangle(Vec2(-30, -15), Vec2(30, 15));
    const std::vector<Hole> holes = {roundHole(Vec2(-20, 0), 4.15, 32), roundHole(Vec2(20, 0), 4.15, 32)};
    const auto pieces = decomposePlate(outer, holes);
    double a = 0;
    for (const auto& p : pieces) {
        EXPECT_GT(area(p), 0.0);
        a += area(p);
    }
    EXPECT_NEAR(a, 60 * 30 - 2 * area(holes[0].boundary), 1e-9);
    EXPECT_EQ(pieces.size(), 64u);
}

TEST(Primitives, TubeWedgesAreClosedConvexAndFillTheWall) {
    const auto wedges = tube(24, 7.0, 10.0, RadiusKind::Circumscribed, 0.0, 5.0);
    ASSERT_EQ(wedges.size(), 24u);
    double v = 0;
    for (const auto& w : wedges) {
        Mesh m = w.toMesh();
        EXPECT_EQ(countOpenEdges(m), 0u);
        EXPECT_TRUE(isConvex(m, 1e-9));
        v += m.signedVolume();
    }
    const double outerArea = area(regularPolygon(24, 10.0, RadiusKind::Circumscribed));
    const double innerArea = area(regularPolygon(24, 7.0, RadiusKind::Inscribed));
    EXPECT_NEAR(v, 5.0 * (outerArea - innerArea), 1e-8);
}

TEST(Primitives, RingSegmentsAreConvexAndInscribedKeepsTheInnerSurfaceOut) {
    const Polygon2 section = regularPolygon(12, 3.0, RadiusKind::Inscribed, 0.0, Vec2(12.0, 0.0));
    const auto segs = ringSegments(section, 0.0, 2 * kPi, 16, true);
    ASSERT_EQ(segs.size(), 16u);
    for (const auto& s : segs) {
        Mesh m = s.toMesh();
        EXPECT_EQ(countOpenEdges(m), 0u);
        EXPECT_TRUE(isConvex(m, 1e-9));
        EXPECT_GT(m.signedVolume(), 0.0);
    }
    // Distance from the axis to the inner face of segment 0 along its bisector.
    const Mesh m0 = segs[0].toMesh();
    const double half = kPi / 16;
    double innermost = 1e9;
    for (const auto& v : m0.vertices) innermost = std::min(innermost, v.head<2>().norm());
    EXPECT_GE(innermost * std::cos(half), 9.0 - 1e-9);
}

TEST(Primitives, ClippedPolytopeStaysClosed) {
    Polytope p = Polytope::box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
    p = p.clipped(Vec3(1, 1, 1).normalized(), 0.5);
    Mesh m = p.toMesh();
    EXPECT_EQ(countOpenEdges(m), 0u);
    EXPECT_TRUE(isConvex(m, 1e-9));
    EXPECT_LT(m.signedVolume(), 8.0);
    EXPECT_GT(m.signedVolume(), 4.0);
    EXPECT_TRUE(p.clipped(Vec3(1, 0, 0), -2.0).empty());
}

TEST(Primitives, PartMeshIsAppendOfClosedPieces) {
    PartBuilder b("plate");
    b.add(plateWithHoles(rectangle(Vec2(-20, -20), Vec2(20, 20)), {roundHole(Vec2::Zero(), 4.1, 32)}, 0, 30));
    Part part = b.build();
    EXPECT_EQ(part.pieces.size(), 32u);
    EXPECT_EQ(countOpenEdges(part.mesh), 0u);
    EXPECT_NO_THROW(validateClosedMesh(part.mesh, "plate"));
    const double bore = area(regularPolygon(32, 4.1, RadiusKind::Inscribed));
    EXPECT_NEAR(part.mesh.signedVolume(), 30 * (1600 - bore), 1e-6);
    for (const auto& piece : part.pieces) EXPECT_GT(piece.thickness(), 0.5);
}

TEST(PegInBore, CentredPegIsValidAndOffsetPegCollides) {
    auto scene = makePegInBore({});
    ASSERT_EQ(scene->parts.size(), 2u);
    EXPECT_NO_THROW(scene->validate());
    CollisionChecker checker(scene, *scene->penetrationTolerance);
    EXPECT_TRUE(checker.isValid(Pose{}));
    Pose p;
    p.translation = Vec3(0.04, 0, 0);
    EXPECT_TRUE(checker.isValid(p));
    p.translation = Vec3(0.06, 0, 0);
    EXPECT_FALSE(checker.isValid(p));
    p.translation = Vec3(0, 0.06, 0);
    EXPECT_FALSE(checker.isValid(p));
    p.translation = Vec3(0, 0, 50.0);  // pulled out along the bore
    EXPECT_TRUE(checker.isValid(p));
    ExtractionProblem problem = makeProblem(scene);
    EXPECT_EQ(problem.startStatus, StartStatus::Valid);
}

TEST(PegInBore, SameInMetres) {
    PegInBoreOptions o;
    o.unit = 0.001;
    auto scene = makePegInBore(o);
    EXPECT_EQ(scene->units, "m");
    CollisionChecker checker(scene, *scene->penetrationTolerance);
    EXPECT_TRUE(checker.isValid(Pose{}));
    Pose p;
    p.translation = Vec3(0.00004, 0, 0);
    EXPECT_TRUE(checker.isValid(p));
    p.translation = Vec3(0.00006, 0, 0);
    EXPECT_FALSE(checker.isValid(p));
    EXPECT_NEAR(scene->scale(), 0.04, 1e-12);
}

TEST(PegInBore, BadOptionsThrow) {
    PegInBoreOptions o;
    o.clearance = 0.0;
    EXPECT_THROW(makePegInBore(o), InputError);
    o.clearance = 6.0;
    EXPECT_THROW(makePegInBore(o), InputError);
}
