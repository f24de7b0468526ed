// The final re-validation walks (checkPath on the pieces, checkPathOnTriangles on the triangles) against brute
// force: they skip only what their bounds prove, so a fin clipped between two valid poses shows in R^3 and with a
// turn, seeded random paths near contact get the verdict of a dense walk, and sliding contact goes in long steps.
#include <gtest/gtest.h>

#include <random>

#include "core/PathCheck.h"
#include "core/Problem.h"
#include "core/TriangleChecker.h"
#include "tests/core/TestGeometry.h"

using namespace unbolt;
using unbolt::test::at;
using unbolt::test::boxPart;
using unbolt::test::twoPartScene;

namespace {

constexpr double kTol = 0.01;

Pose turnedAbout(double angle, const Eigen::Vector3d& axis, const Pose& base = Pose()) {
    Pose p = base;
    p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized())) * base.rotation;
    return p;
}

/// A fin: one triangle, a flat surface piece (mesh and piece alike).
Part finPart(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    Part fin;
    fin.name = "fin";
    fin.source = "test";
    fin.mesh.vertices = {a, b, c};
    fin.mesh.triangles = {{0, 1, 2}};
    fin.pieces.push_back(ConvexPiece::fromTriangle(a, b, c));
    return fin;
}

/// Adds `extra`'s mesh and pieces to `part`.
void merge(Part& part, const Part& extra) {
    part.mesh.append(extra.mesh);
    part.pieces.insert(part.pieces.end(), extra.pieces.begin(), extra.pieces.end());
}

ProblemOptions withTolerance(bool rotation) {
    ProblemOptions o;
    o.rotation = rotation;
    o.penetrationTolerance = kTol;
    return o;
}

/// Deepest depth (pieces or triangles) over poses every `step` of moving-point displacement along the path.
template <typename Depth>
double denseMaxDepth(const ExtractionProblem& p, const std::vector<Pose>& path, double step, Depth&& depth) {
    double deepest = depth(path.front());
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const double bound = pointTravel(path[i], path[i + 1], p.scene->movingRadius());
        const int n = std::max(1, static_cast<int>(std::ceil(bound / step)));
        for (int k = 1; k <= n; ++k) deepest = std::max(deepest, depth(interpolate(path[i], path[i + 1], double(k) / n)));
    }
    return deepest;
}

}  // namespace

TEST(Revalidation, TriangleTravelIsTheGapOverTheClosingRate) {
    // A unit cube 1.3 from a wall, then resting 0.3 tol deep in it.
    auto scene = twoPartScene(boxPart("cube", {0, 0, 0}, {1, 1, 1}), boxPart("wall", {2.3, -5, -5}, {4, 5, 5}));
    const TriangleChecker tri(scene, kTol);
    const double limit = 0.5 * kTol, radius = 10.0;
    const Eigen::Vector3d none = Eigen::Vector3d::Zero();
    TriangleChecker::Travel r = tri.contactTravel(at(0, 0, 0), {1, 0, 0}, none, radius, limit);
    EXPECT_NEAR(r.travel, 1.3 + limit, 1e-9);
    EXPECT_EQ(r.depth, 0.0);
    EXPECT_NEAR(tri.contactTravel(at(0, 0, 0), {2, 0, 0}, none, radius, limit).travel, (1.3 + limit) / 2, 1e-9);
    // Beyond the search radius: the radius plus the limit over the top speed.
    EXPECT_NEAR(tri.contactTravel(at(0, 0, 0), {1, 0, 0}, none, 1.0, limit).travel, 1.0 + limit, 1e-9);
    const Pose touching = at(1.3 + 0.3 * kTol, 0, 0);
    r = tri.contactTravel(touching, {1, 0, 0}, none, radius, limit);
    EXPECT_NEAR(r.depth, 0.3 * kTol, 1e-9);
    EXPECT_NEAR(r.travel, 0.2 * kTol, 1e-9);
    // Along the wall nothing nearby closes in (the wall's side 4 away does), turning about its normal neither.
    EXPECT_NEAR(tri.contactTravel(touching, {0, 1, 0}, none, radius, limit).travel, 4.0 + limit, 1e-9);
    EXPECT_NEAR(tri.contactTravel(touching, {0, 1, 0}, none, 1.0, limit).travel, 1.0 + limit, 1e-9);
    const double top = std::sqrt(0.75);  // the cube's half diagonal: its top point speed per radian
    EXPECT_NEAR(tri.contactTravel(touching, none, {1, 0, 0}, 1.0, limit).travel, (1.0 + limit) / top, 1e-9);
    // Turning about z tilts the contact face: bounded by the corner's rate and the curvature of its circle.
    const double t = tri.contactTravel(touching, none, {0, 0, 1}, radius, limit).travel;
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 0.2 * kTol / 0.5 + 1e-12);  // a corner 0.5 off the centre across the normal closes at 0.5
    // Past the limit: no proof.
    EXPECT_EQ(tri.contactTravel(at(1.3 + 0.6 * kTol, 0, 0), {0, 1, 0}, none, radius, limit).travel, 0.0);
}

TEST(Revalidation, TriangleTravelOfATurnCountsTheCurvatureOfEachVertexCircle) {
    // Two radial fins (in the plane y = 0, from radius 1 to 1.1) turn about z around a post whose faces are
    // 0.5 tol inside them: the fins' vertices move along the faces at first (no closing rate), but their
    // circles bend into the post. The first pose deeper than the limit is at 1 - cos(angle) = 0.5 tol + limit.
    Part fins = finPart({1, 0, -0.1}, {1, 0, 0.1}, {1.1, 0, 0});
    merge(fins, finPart({-1, 0, 0.1}, {-1, 0, -0.1}, {-1.1, 0, 0}));
    const double gap = 0.5 * kTol, limit = 0.5 * kTol;
    auto scene = twoPartScene(fins, boxPart("post", {-1 + gap, -0.5, -1}, {1 - gap, 0.5, 1}));
    const TriangleChecker tri(scene, kTol);
    const double firstDeep = std::acos(1 - gap - limit);
    const TriangleChecker::Travel r = tri.contactTravel(Pose(), Eigen::Vector3d::Zero(), {0, 0, 1}, 1.0, limit);
    EXPECT_EQ(r.depth, 0.0);
    EXPECT_LE(r.travel, firstDeep);
    EXPECT_GT(r.travel, 0.9 * firstDeep);  // the circle's own curvature: the bound is nearly tight
    // The walks: a turn to 0.1 rad (the vertices just reach the faces) passes, one to 0.3 rad (4 tol deep) not.
    const ExtractionProblem p = makeProblem(scene, withTolerance(true));
    EXPECT_TRUE(checkPathOnTriangles(p, {Pose(), turnedAbout(0.1, Eigen::Vector3d::UnitZ())}).valid);
    EXPECT_FALSE(checkPathOnTriangles(p, {Pose(), turnedAbout(0.3, Eigen::Vector3d::UnitZ())}).valid);
}

TEST(Revalidation, RejectsAFinClippedBetweenTwoValidPosesInR3) {
    // A box 2.8 tol wide in x slides over a fin standing 2 tol into it: both ends 0.9 tol deep, 1.4 tol halfway.
    const double x0 = 0.5;
    const Part fin = finPart({x0, -3, 2 * kTol}, {x0, 3, 2 * kTol}, {x0, 0, -5});
    auto scene = twoPartScene(boxPart("box", {0, -1, 0}, {2.8 * kTol, 1, 1}), fin);
    const ExtractionProblem p = makeProblem(scene, withTolerance(false));
    const TriangleChecker tri(scene, kTol);
    const Pose a = at(x0 - 1.9 * kTol, 0, 0), b = at(x0 - 0.9 * kTol, 0, 0);
    for (const Pose& end : {a, b}) {
        ASSERT_NEAR(p.checker->penetrationDepth(end), 0.9 * kTol, 1e-9);
        ASSERT_NEAR(tri.penetrationDepth(end), 0.9 * kTol, 1e-9);
    }
    ASSERT_NEAR(p.checker->penetrationDepth(interpolate(a, b, 0.5)), 1.4 * kTol, 1e-9);
    ASSERT_NEAR(tri.penetrationDepth(interpolate(a, b, 0.5)), 1.4 * kTol, 1e-9);
    const PathCheckResult pieces = checkPath(p, {a, b}), triangles = checkPathOnTriangles(p, {a, b});
    EXPECT_FALSE(pieces.valid);
    EXPECT_FALSE(triangles.valid);
    EXPECT_EQ(triangles.firstInvalidSegment, 0);
    EXPECT_GT(triangles.maxDepth, kTol);
    // The verdict stands after the first invalid segment: a longer path is walked no further.
    const std::vector<Pose> longer = {a, b, at(x0 + 0.5, 0, 0), at(x0 + 0.5, 0, 1)};
    EXPECT_EQ(checkPathOnTriangles(p, longer).posesChecked, triangles.posesChecked);
    EXPECT_EQ(checkPath(p, longer).posesChecked, pieces.posesChecked);
    EXPECT_EQ(checkPath(p, longer).firstInvalidSegment, 0);
    // A lower fin (0.8 tol) is passed: both walks accept it.
    auto low = twoPartScene(boxPart("box", {0, -1, 0}, {2.8 * kTol, 1, 1}),
                            finPart({x0, -3, 0.8 * kTol}, {x0, 3, 0.8 * kTol}, {x0, 0, -5}));
    const ExtractionProblem q = makeProblem(low, withTolerance(false));
    EXPECT_TRUE(checkPath(q, {a, b}).valid);
    EXPECT_TRUE(checkPathOnTriangles(q, {a, b}).valid);
}

TEST(Revalidation, RejectsAFinClippedBetweenTwoValidPosesWhileTurning) {
    // A bar 2.8 tol thin in y turns about z over a narrow fin at radius 0.9 standing 2 tol into it: both ends
    // 0.9 tol deep (the fin 0.5 tol off the bar's mid-plane), 1.4 tol halfway; a drift in x rides along.
    auto scene = twoPartScene(boxPart("bar", {-1, -1.4 * kTol, 0}, {1, 1.4 * kTol, 0.2}),
                              finPart({0.88, 0, 2 * kTol}, {0.92, 0, 2 * kTol}, {0.9, 0, -5}));
    const ExtractionProblem p = makeProblem(scene, withTolerance(true));
    const TriangleChecker tri(scene, kTol);
    const double angle = 0.5 * kTol / 0.9;
    const Pose a = turnedAbout(-angle, Eigen::Vector3d::UnitZ(), at(-0.01, 0, 0));
    const Pose b = turnedAbout(angle, Eigen::Vector3d::UnitZ(), at(0.01, 0, 0));
    for (const Pose& end : {a, b}) {
        ASSERT_LT(p.checker->penetrationDepth(end), 0.95 * kTol);
        ASSERT_LT(tri.penetrationDepth(end), 0.95 * kTol);
    }
    ASSERT_GT(p.checker->penetrationDepth(interpolate(a, b, 0.5)), 1.3 * kTol);
    ASSERT_GT(tri.penetrationDepth(interpolate(a, b, 0.5)), 1.2 * kTol);
    EXPECT_FALSE(checkPath(p, {a, b}).valid);
    EXPECT_FALSE(checkPathOnTriangles(p, {a, b}).valid);
    // A turn that keeps the fin at least 0.7 tol off the bar's mid-plane (0.7 tol deep at most) is accepted.
    const Pose c = turnedAbout(-0.7 * kTol / 0.9, Eigen::Vector3d::UnitZ());
    const Pose d = turnedAbout(-2.0 * kTol / 0.9, Eigen::Vector3d::UnitZ());
    ASSERT_LT(tri.penetrationDepth(c), 0.75 * kTol);
    EXPECT_TRUE(checkPath(p, {c, d}).valid);
    EXPECT_TRUE(checkPathOnTriangles(p, {c, d}).valid);
}

TEST(Revalidation, SlidingAndTurningInContactGoesInLongSteps) {
    // A box resting 0.5 tol deep on a plate slides 100 tolerances along it, then turns a quarter turn on it.
    auto scene = twoPartScene(boxPart("box", {0, 0, 0}, {1, 1, 1}), boxPart("plate", {-5, -5, -1}, {5, 5, 0}));
    const ExtractionProblem p = makeProblem(scene, withTolerance(true));
    const Pose a = at(0, 0, -0.5 * kTol), b = at(100 * kTol, 0, -0.5 * kTol);
    const Pose c = turnedAbout(M_PI / 2, Eigen::Vector3d::UnitZ(), b);
    const PathCheckResult tri = checkPathOnTriangles(p, {a, b, c});
    EXPECT_TRUE(tri.valid);
    EXPECT_NEAR(tri.maxDepth, 0.5 * kTol, 1e-9);
    // The old walk stepped a tolerance at a time in contact: 100 poses for the slide, ~90 for the turn.
    EXPECT_LE(tri.posesChecked, 20u);
    EXPECT_TRUE(checkPath(p, {a, b}).valid);
    EXPECT_LE(checkPath(p, {a, b}).posesChecked, 20u);
    // Sinking while sliding is rejected.
    EXPECT_FALSE(checkPathOnTriangles(p, {a, at(100 * kTol, 0, -2 * kTol)}).valid);
    EXPECT_FALSE(checkPath(p, {a, at(100 * kTol, 0, -2 * kTol)}).valid);
}

namespace {

/// Seeded random two- and three-pose paths among a plate, a post and two fins, starting in tolerated contact
/// half the time: each walk's verdict is the dense walk's (every 0.05 tol of displacement), within 5% of the
/// tolerance (the dense walk's poses are not the walk's).
void compareWithDenseWalk(bool rotation, unsigned seed) {
    Part fixed = boxPart("plate", {-2, -2, -1}, {2, 2, 0});
    merge(fixed, boxPart("post", {0.2, -0.2, 0}, {0.5, 0.2, 0.5}));
    merge(fixed, finPart({-0.3, -3, 2 * kTol}, {-0.3, 3, 2 * kTol}, {-0.3, 0, -5}));
    merge(fixed, finPart({-0.6, -3, 0.8 * kTol}, {-0.6, 3, 0.8 * kTol}, {-0.6, 0, -5}));
    auto scene = twoPartScene(boxPart("block", {-1.4 * kTol, -0.1, 0}, {1.4 * kTol, 0.1, 0.2}), fixed);
    const ExtractionProblem p = makeProblem(scene, withTolerance(rotation));
    const TriangleChecker tri(scene, kTol);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int validTri = 0, invalidTri = 0, validPieces = 0, invalidPieces = 0;
    const double near[] = {-0.3, -0.6, 0.2 - 1.4 * kTol, 0.5 + 1.4 * kTol};
    for (int i = 0; i < 60; ++i) {
        const double push = i % 2 ? (0.75 + 0.25 * u(rng)) * kTol : 4 * kTol * u(rng);
        const double x = near[i % 4] - 1.4 * kTol + push;
        std::vector<Pose> path{at(x, 0.5 * u(rng), -kTol * 0.5 * (1 + u(rng)))};
        for (int k = 0; k < 1 + i % 2; ++k) {
            const Pose& last = path.back();
            Pose next = at(last.translation.x() + (i % 2 ? 4.5 + 3.5 * u(rng) : 8 * u(rng)) * kTol,
                           last.translation.y() + 0.05 * u(rng), last.translation.z() + (i % 3 ? 0.0 : 0.5 * kTol * u(rng)));
            if (rotation)
                next.rotation = last.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * u(rng), Eigen::Vector3d(u(rng), u(rng), 3).normalized()));
            path.push_back(next);
        }
        if (rotation) {
            const Eigen::Quaterniond start(Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d::UnitZ()));
            for (auto& pose : path) pose.rotation = start * pose.rotation;
        }
        const double densePieces = denseMaxDepth(p, path, 0.05 * kTol, [&](const Pose& q) { return p.checker->penetrationDepth(q); });
        const double denseTri = denseMaxDepth(p, path, 0.05 * kTol, [&](const Pose& q) { return tri.penetrationDepth(q); });
        const PathCheckResult pieces = checkPath(p, path), triangles = checkPathOnTriangles(p, path);
        if (pieces.valid) {
            EXPECT_LE(densePieces, 1.05 * kTol) << "seed " << seed << " path " << i;
        } else {
            EXPECT_GT(densePieces, 0.95 * kTol) << "seed " << seed << " path " << i;
        }
        if (triangles.valid) {
            EXPECT_LE(denseTri, 1.05 * kTol) << "seed " << seed << " path " << i;
        } else {
            EXPECT_GT(denseTri, 0.95 * kTol) << "seed " << seed << " path " << i;
        }
        EXPECT_LE(triangles.maxDepth, denseTri + 0.05 * kTol) << "path " << i;  // the walk measures real poses
        (pieces.valid ? validPieces : invalidPieces)++;
        (triangles.valid ? validTri : invalidTri)++;
    }
    EXPECT_GT(validTri, 5);  // both outcomes occur, so the comparison means something
    EXPECT_GT(invalidTri, 5);
    EXPECT_GT(validPieces, 5);
    EXPECT_GT(invalidPieces, 5);
}

}  // namespace

TEST(Revalidation, RandomTranslationsAgreeWithADenseWalk) { compareWithDenseWalk(false, 7); }

TEST(Revalidation, RandomTurningPathsAgreeWithADenseWalk) { compareWithDenseWalk(true, 29); }
