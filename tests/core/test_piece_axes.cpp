// The checker's cheap certificates (core/PieceAxes.cpp, CollisionChecker::contactTravel):
// - a piece's face-normal slabs prove a point deep inside it only when they are all its faces (a closed mesh
//   whose every triangle is a hull face); a dented "convex" mesh, an open one or a triangle proves nothing;
// - a turn about the part's own axis advances by the points' distance from that axis, soundly;
// - the separating axis theorem on two complete pieces (face normals and edge cross products) finds EPA's depth;
// - GJK's answers remembered per placement (PairMemo) are given back only for the same structures, pair and bits.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/BulletShapes.h"
#include "core/CollisionChecker.h"
#include "core/detail/PairMemo.h"
#include "core/detail/PieceAxes.h"
#include "tests/core/TestGeometry.h"

using namespace unbolt;

namespace {

Mesh cube(double side) { return boxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(side)); }

int vertexAt(const Mesh& m, const Eigen::Vector3d& p) {
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
        if ((m.vertices[i] - p).norm() < 1e-12) return static_cast<int>(i);
    return -1;
}

/// A one-point hull at p (the point whose depth vertexDeeper judges).
std::unique_ptr<btConvexHullShape> pointShape(const Eigen::Vector3d& p) { return detail::makeHullShape({p}); }

/// Every pose at 64 points along p + s (v, w), s in (0, travel], is at most `limit` deep.
void expectWithinAlong(const CollisionChecker& checker, const Pose& p, const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                       double travel, double limit, int trial) {
    for (int k = 1; k <= 64; ++k) {
        const double s = travel * k / 64;
        Pose q = p;
        q.translation += s * v;
        q.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(s, w)) * p.rotation;
        ASSERT_LE(checker.penetrationDepth(q), limit * (1 + 1e-9)) << "trial " << trial << " at " << s;
    }
}
}  // namespace

TEST(PieceAxes, OnlyAClosedMeshOfHullFacesIsComplete) {
    EXPECT_TRUE(detail::pieceAxes(ConvexPiece::fromMesh(cube(10))).complete);
    EXPECT_TRUE(detail::pieceAxes(ConvexPiece::fromPoints(cube(10).vertices)).complete);

    // A corner pushed in: the mesh is not convex, its hull has a face (x + y + z = 20) no triangle has.
    Mesh dented = cube(10);
    const int corner = vertexAt(dented, Eigen::Vector3d::Constant(10));
    ASSERT_GE(corner, 0);
    dented.vertices[static_cast<std::size_t>(corner)] = Eigen::Vector3d::Constant(6);
    EXPECT_FALSE(detail::pieceAxes(ConvexPiece::fromMesh(dented)).complete);

    // An open box (one face's two triangles dropped): its slabs do not close it.
    Mesh open = cube(10);
    open.triangles.resize(open.triangles.size() - 2);
    EXPECT_FALSE(detail::pieceAxes(ConvexPiece::fromMesh(open)).complete);

    const auto flat = ConvexPiece::fromTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    EXPECT_FALSE(detail::pieceAxes(flat).complete);
}

TEST(PieceAxes, AVertexIsDeeperOnlyPastTheDepthFromEveryFace) {
    const detail::PieceAxes axes = detail::pieceAxes(ConvexPiece::fromMesh(cube(1)));
    ASSERT_TRUE(axes.complete);
    const btTransform id = btTransform::getIdentity();
    // 0.05 from the bottom face, 0.5 from the others.
    const auto p = pointShape({0.5, 0.5, 0.05});
    EXPECT_TRUE(detail::vertexDeeper(*p, id, axes, 0.04));
    EXPECT_FALSE(detail::vertexDeeper(*p, id, axes, 0.06));
    // Placed by the transform: lifted 0.1, it is 0.15 deep.
    btTransform up = id;
    up.setOrigin(btVector3(0, 0, 0.1));
    EXPECT_TRUE(detail::vertexDeeper(*p, up, axes, 0.14));
    EXPECT_FALSE(detail::vertexDeeper(*p, up, axes, 0.16));
    // Outside: never.
    EXPECT_FALSE(detail::vertexDeeper(*pointShape({0.5, 0.5, 1.2}), id, axes, 0.0));
}

TEST(PieceAxes, ADentedConvexPieceKeepsTheHullsVerdict) {
    // The dented cube above as one "convex" piece (the checker uses its hull). A small box in the corner the
    // hull cuts off, its lowest corner 0.4 tolerances through the hull's face x + y + z = 20: within the
    // tolerance, so valid, though that corner lies well inside the cube's six face slabs (the face no triangle
    // has is what bounds it).
    Mesh dented = cube(10);
    dented.vertices[static_cast<std::size_t>(vertexAt(dented, Eigen::Vector3d::Constant(10)))] =
        Eigen::Vector3d::Constant(6);
    Part fixed;
    fixed.name = "dented";
    fixed.source = "test";
    fixed.mesh = dented;
    fixed.pieces.push_back(ConvexPiece::fromMesh(dented));
    const double tol = 0.01;
    const double tip = 20.0 / 3.0 - 0.4 * tol / std::sqrt(3.0);
    Mesh probe = boxMesh(Eigen::Vector3d::Constant(tip), Eigen::Vector3d::Constant(tip + 0.5));
    Part moving;
    moving.name = "probe";
    moving.source = "test";
    moving.mesh = probe;
    moving.pieces.push_back(ConvexPiece::fromMesh(probe));
    const CollisionChecker checker(test::twoPartScene(moving, fixed), tol);
    EXPECT_TRUE(checker.isValid(Pose{}));
    EXPECT_NEAR(checker.penetrationDepth(Pose{}), 0.4 * tol, 0.05 * tol);
    // 3 tolerances through: invalid.
    const double in = -2.6 * tol / std::sqrt(3.0);
    EXPECT_FALSE(checker.isValid(test::at(in, in, in)));
}

TEST(PieceAxes, AHullsEdgesAreTheEdgesBetweenFacesNotTheirDiagonals) {
    // A cube's 12 triangles have 18 edges in 9 directions; its hull has 12 edges in 3.
    const detail::PieceAxes box = detail::pieceAxes(ConvexPiece::fromMesh(cube(2)));
    ASSERT_EQ(box.edges.size(), 3u);
    for (const btVector3& e : box.edges) EXPECT_NEAR(std::abs(e.x()) + std::abs(e.y()) + std::abs(e.z()), 1.0, 1e-12);
    // A tetrahedron: 6 edges, no two parallel.
    const detail::PieceAxes tet =
        detail::pieceAxes(ConvexPiece::fromPoints({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
    EXPECT_EQ(tet.edges.size(), 6u);
    // A surface triangle is not complete: no edges (its depth is EPA's to judge).
    EXPECT_TRUE(detail::pieceAxes(ConvexPiece::fromTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0})).edges.empty());
}

TEST(SeparatingAxes, TheLeastOverlapOverFacesAndEdgeCrossesIsEpasDepth) {
    // Random convex hulls of 6 points, the moving one turned at random and pushed into the fixed one from a
    // random side: over the whole set of axes the least overlap is the penetration depth (EPA's, exact on
    // polytopes), and the face axes alone are not enough (edge-to-edge contacts).
    std::mt19937_64 rng(20261221);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto hull = [&] {
        std::vector<Eigen::Vector3d> pts;
        for (int i = 0; i < 6; ++i) pts.emplace_back(g(rng), g(rng), g(rng));
        return ConvexPiece::fromPoints(pts);
    };
    int whole = 0, byEdges = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const ConvexPiece a = hull(), b = hull();
        const auto ma = detail::makeHullShape(a.points), fb = detail::makeHullShape(b.points);
        const detail::PieceAxes axA = detail::pieceAxes(a), axB = detail::pieceAxes(b);
        ASSERT_TRUE(axA.complete && axB.complete) << "trial " << trial;
        const Eigen::Quaterniond q(
            Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized()));
        Pose pose;
        pose.rotation = q;
        pose.translation = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized() * (0.5 + 1.5 * u(rng));
        const btTransform tf = detail::movingTransform(pose, Eigen::Vector3d::Zero());
        btGjkEpaSolver2::sResults r;
        if (detail::pairDistance(*ma, tf, *fb, btTransform::getIdentity(), r)) continue;  // apart
        const double epa = detail::overlapDepth(*ma, tf, *fb, btTransform::getIdentity());
        double least = 1e300, leastFaces = 1e300;
        int visited = 0;
        const std::size_t faces = axA.axes.size() + axB.axes.size();
        const bool all = detail::forEachSatAxis(*ma, tf, axA, *fb, axB, [&](const btVector3& n, double gap) {
            EXPECT_NEAR(n.length(), 1.0, 1e-12);
            least = std::min(least, -gap);
            if (static_cast<std::size_t>(visited++) < faces) leastFaces = least;
            return true;
        });
        if (!all) continue;  // two edges nearly parallel (or over the work limit): EPA's case
        ++whole;
        EXPECT_NEAR(least, epa, 1e-9) << "trial " << trial;
        byEdges += leastFaces > epa + 1e-6;
        // And the verdict against a depth either side of it.
        EXPECT_EQ(detail::axisDepth(*ma, tf, axA, *fb, axB, epa * 1.01 + 1e-9), detail::AxisDepth::Shallow);
        EXPECT_EQ(detail::axisDepth(*ma, tf, axA, *fb, axB, epa * 0.99 - 1e-3), detail::AxisDepth::Deep);
    }
    EXPECT_GE(whole, 100);   // of 200 (132 with this seed)
    EXPECT_GE(byEdges, 30);  // contacts whose depth only an edge cross product gives
}

TEST(PairMemo, GivesBackAnAnswerOnlyForTheSameOwnerPairAndTransform) {
    detail::PairMemo memo;
    int computed = 0;
    const auto ask = [&](std::uint64_t owner, const btTransform& tf, std::size_t m, std::size_t f, double d) {
        btGjkEpaSolver2::sResults r;
        const bool apart = memo.distance(owner, tf, m, f, r, [&](btGjkEpaSolver2::sResults& out) {
            ++computed;
            out.distance = d;
            return d > 0;
        });
        EXPECT_EQ(apart, r.distance > 0);
        return static_cast<double>(r.distance);
    };
    btTransform tf = btTransform::getIdentity();
    tf.setOrigin(btVector3(1, 2, 3));
    EXPECT_EQ(ask(1, tf, 0, 0, 0.5), 0.5);
    EXPECT_EQ(ask(1, tf, 0, 0, 9.0), 0.5);  // remembered
    EXPECT_EQ(computed, 1);
    EXPECT_EQ(ask(2, tf, 0, 0, -0.25), -0.25);  // other structures
    EXPECT_EQ(ask(1, tf, 1, 0, 0.75), 0.75);    // other pair
    EXPECT_EQ(ask(1, tf, 0, 1, 0.125), 0.125);
    btTransform nudged = tf;
    nudged.setOrigin(btVector3(1, 2, std::nextafter(3.0, 4.0)));  // one bit off
    EXPECT_EQ(ask(1, nudged, 0, 0, 2.0), 2.0);
    btTransform turned = tf;
    turned.setRotation(btQuaternion(btVector3(0, 0, 1), 1e-12));
    EXPECT_EQ(ask(1, turned, 0, 0, 3.0), 3.0);
    EXPECT_EQ(computed, 6);
    EXPECT_EQ(ask(1, tf, 0, 0, 9.0), 0.5);  // still there
    for (std::size_t k = 0; k < 32; ++k) ask(7, tf, k, k, 1.0);  // 32 newer answers push it out
    EXPECT_EQ(ask(1, tf, 0, 0, 9.0), 9.0);
}

TEST(ContactTravel, ATurnAboutThePartsOwnAxisGoesByTheDistanceFromIt) {
    // A square rod 1 x 1 x 20 in a square channel 1.2 x 1.2 (four walls): turned about its own axis z it first
    // touches at 13.1 deg (corner radius 0.707 reaching the wall at 0.6). From the centre its points are up to
    // 10.05 away: the scalar bound steps ~14x shorter.
    Part walls;
    walls.name = "channel";
    walls.source = "test";
    for (const auto& [lo, hi] : std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>{
             {{0.6, -2, -10}, {2, 2, 10}}, {{-2, -2, -10}, {-0.6, 2, 10}}, {{-0.6, 0.6, -10}, {0.6, 2, 10}},
             {{-0.6, -2, -10}, {0.6, -0.6, 10}}}) {
        walls.pieces.push_back(ConvexPiece::fromMesh(boxMesh(lo, hi)));
        walls.mesh = boxMesh(lo, hi);
    }
    const auto scene =
        test::twoPartScene(test::boxPart("rod", {-0.5, -0.5, -10}, {0.5, 0.5, 10}), walls);
    const double tol = 0.001, limit = 0.5 * tol, radius = 1.0;
    const CollisionChecker checker(scene, tol);
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), still = Eigen::Vector3d::Zero();
    const double scalar = checker.contactTravel(Pose{}, still, 1.0, radius, limit);
    const double axial = checker.contactTravel(Pose{}, still, z, radius, limit);
    const double contact = M_PI / 4 - std::acos(0.6 / std::sqrt(0.5));
    EXPECT_GT(axial, 10 * scalar);
    EXPECT_LT(axial, contact);  // sound: short of the first contact
    EXPECT_GT(axial, 0.5 * contact);

    // Seeded turns about axes near z with some translation, from poses turned a little: every pose along
    // what the bound allows is within the limit.
    std::mt19937_64 rng(15);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int trial = 0; trial < 40; ++trial) {
        Pose p;
        p.rotation = Eigen::AngleAxisd(0.15 * g(rng), z);
        p.translation = Eigen::Vector3d(0.03 * g(rng), 0.03 * g(rng), 0.0);
        if (!checker.isValid(p) || checker.penetrationDepth(p) > limit) continue;
        const Eigen::Vector3d axis = (z + 0.05 * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
        const Eigen::Vector3d w = (trial % 2 ? 1.0 : -1.0) * axis, v = 0.02 * Eigen::Vector3d(g(rng), g(rng), 0);
        const double travel = checker.contactTravel(p, v, w, radius, limit);
        ASSERT_GE(travel, checker.contactTravel(p, v, w.norm(), radius, limit) - 1e-12);
        expectWithinAlong(checker, p, v, w, travel, limit, trial);
        if (::testing::Test::HasFatalFailure()) return;
    }
}

TEST(ContactTravel, ATurnAboutAWallsNormalIsNotBoundByThatWall) {
    // A plate 4 x 4 x 1 between a floor and a ceiling 0.05 away, side walls 0.5 from its edges. Turned about z
    // (the floor's normal) no point moves toward the floor or the ceiling: only the side walls bound the turn
    // (gap 0.5 over a corner radius of 2.87: 0.17 rad; first contact at 17.1 deg). The bound that ignores the
    // direction stops at the floor's 0.05 / 2.87.
    Part walls;
    walls.name = "slot";
    walls.source = "test";
    for (const auto& [lo, hi] : std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>{
             {{-4, -4, 0.55}, {4, 4, 1.5}}, {{-4, -4, -1.5}, {4, 4, -0.55}}, {{2.5, -4, -0.55}, {4, 4, 0.55}},
             {{-4, -4, -0.55}, {-2.5, 4, 0.55}}, {{-2.5, 2.5, -0.55}, {2.5, 4, 0.55}},
             {{-2.5, -4, -0.55}, {2.5, -2.5, 0.55}}}) {
        walls.pieces.push_back(ConvexPiece::fromMesh(boxMesh(lo, hi)));
        walls.mesh = boxMesh(lo, hi);
    }
    const auto scene = test::twoPartScene(test::boxPart("plate", {-2, -2, -0.5}, {2, 2, 0.5}), walls);
    const double tol = 0.001, limit = 0.5 * tol, radius = 2.0;
    const CollisionChecker checker(scene, tol);
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), still = Eigen::Vector3d::Zero();
    const double scalar = checker.contactTravel(Pose{}, still, 1.0, radius, limit);
    const double axial = checker.contactTravel(Pose{}, still, z, radius, limit);
    const double corner = std::sqrt(8.25), contact = M_PI / 4 - std::acos(2.5 / std::sqrt(8.0));
    EXPECT_NEAR(scalar, (0.05 + limit) / corner, 1e-3);
    EXPECT_GT(axial, 0.9 * (0.5 + limit) / corner);
    EXPECT_LT(axial, contact);  // sound: short of the first contact

    // Seeded turns (about axes near z, and about any axis) with some translation: every pose along what the
    // bound allows is within the limit.
    std::mt19937_64 rng(16);
    std::normal_distribution<double> g(0.0, 1.0);
    int tested = 0;
    for (int trial = 0; trial < 60; ++trial) {
        Pose p;
        p.rotation = Eigen::AngleAxisd(0.3 * g(rng), z);
        p.translation = Eigen::Vector3d(0.1 * g(rng), 0.1 * g(rng), 0.02 * g(rng));
        if (!checker.isValid(p) || checker.penetrationDepth(p) > limit) continue;
        const Eigen::Vector3d noise(g(rng), g(rng), g(rng));
        const Eigen::Vector3d axis = trial % 3 == 0 ? noise.normalized() : (z + 0.02 * noise).normalized();
        const Eigen::Vector3d w = (trial % 2 ? 1.0 : -1.0) * axis, v = 0.05 * Eigen::Vector3d(g(rng), g(rng), g(rng));
        const double travel = checker.contactTravel(p, v, w, radius, limit);
        ASSERT_GE(travel, 0.0);
        ++tested;
        expectWithinAlong(checker, p, v, w, travel, limit, trial);
        if (::testing::Test::HasFatalFailure()) return;
    }
    EXPECT_GT(tested, 30);
}
