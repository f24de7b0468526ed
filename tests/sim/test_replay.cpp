// Physical replay: a valid extraction is confirmed, a path through a wall is flagged.
#include <gtest/gtest.h>

#include <limits>

#include "assets/PegInBore.h"
#include "assets/Scenarios.h"
#include "core/Errors.h"
#include "sim/Replay.h"
#include "tests/core/TestGeometry.h"

using unbolt::test::at;
using namespace unbolt;
using namespace unbolt::sim;

namespace {
ExtractionProblem peg(double clearance = 0.05) {
    assets::PegInBoreOptions o;
    o.clearance = clearance;
    o.boreLength = 10.0;
    return makeProblem(assets::makePegInBore(o));
}
}  // namespace

TEST(Replay, ConfirmsAStraightExtraction) {
    ExtractionProblem p = peg();
    const ReplayResult r = replayPath(p, {at(0, 0, 0), at(0, 0, 22)});
    EXPECT_EQ(r.status, "ok");
    EXPECT_TRUE(r.followed) << "max tracking error " << r.maxTrackingError;
    EXPECT_TRUE(r.separated);
    EXPECT_LE(r.maxPenetration, p.tolerance);
    EXPECT_TRUE(r.physical);
    EXPECT_NEAR(r.finalPose.translation.z(), 22.0, r.followTolerance);
}

TEST(Replay, ConfirmsAGrazingExtraction) {
    // Slightly off-centre in the bore (within clearance): the wall is touched but never entered.
    ExtractionProblem p = peg();
    const ReplayResult r = replayPath(p, {at(0, 0, 0), at(0.04, 0, 1), at(0.04, 0, 22)});
    EXPECT_TRUE(r.physical) << "err " << r.maxTrackingError << " depth " << r.maxPenetration;
}

TEST(Replay, FlagsAPathThroughAWall) {
    ExtractionProblem p = peg();
    // Sideways through the block while still in the bore, then up.
    const ReplayResult r = replayPath(p, {at(0, 0, 0), at(30, 0, 0), at(30, 0, 22)});
    EXPECT_EQ(r.status, "ok");
    EXPECT_FALSE(r.physical);
    EXPECT_TRUE(!r.followed || r.maxPenetration > p.tolerance);
    EXPECT_FALSE(r.followed);
    EXPECT_EQ(r.firstDeviationSegment, 0);
    EXPECT_GT(r.maxContactImpulse, 0.0);  // the wall pushed back
}

TEST(Replay, StepsProvenClearSkipTheNarrowphaseAndAWallStillStops) {
    // A unit cube driven 2 along x into a fixed cube whose face is 1 away: the first stretch is proven clear
    // by the exact pieces (SimOptions::clearSkipFactor), the wall still stops the part.
    ProblemOptions o;
    o.penetrationTolerance = 1e-3;
    const ExtractionProblem p = makeProblem(test::twoPartScene(test::boxPart("moving", {0, 0, 0}, {1, 1, 1}),
                                                               test::boxPart("fixed", {2, 0, 0}, {3, 1, 1})), o);
    const std::vector<Pose> into{at(0, 0, 0), at(2, 0, 0)};
    const ReplayResult r = replayPath(p, into);
    EXPECT_GT(r.clearSteps, r.steps / 4);
    EXPECT_LT(r.clearSteps, r.steps);
    EXPECT_FALSE(r.followed);
    EXPECT_GT(r.contactSteps, 0u);
    EXPECT_LT(r.finalPose.translation.x(), 1.0 + r.followTolerance);  // stopped at the face, not through it
    SimOptions never;
    never.clearSkipFactor = 0.0;
    const ReplayResult all = replayPath(p, into, {}, never);
    EXPECT_EQ(all.clearSteps, 0u);
    EXPECT_EQ(all.followed, r.followed);
    EXPECT_NEAR(all.finalPose.translation.x(), r.finalPose.translation.x(), p.tolerance);
    EXPECT_NEAR(all.maxTrackingError, r.maxTrackingError, p.tolerance);
}

TEST(Replay, ConfirmsTheTBoltReferencePath) {
    const assets::Scenario s = assets::makeScenario("t-bolt");
    ExtractionProblem p = makeProblem(s.scene);
    std::vector<Pose> path;
    for (const auto& t : s.referencePath) path.push_back(at(t.x(), t.y(), t.z()));
    const ReplayResult r = replayPath(p, path);
    EXPECT_TRUE(r.physical) << "err " << r.maxTrackingError << " depth " << r.maxPenetration;
}

TEST(Replay, EmptyAndNonFinitePaths) {
    ExtractionProblem p = peg(0.5);
    EXPECT_EQ(replayPath(p, {}).status, "empty-path");
    EXPECT_THROW(replayPath(p, {at(0, 0, 0), at(0, std::numeric_limits<double>::quiet_NaN(), 1)}), InputError);
}

TEST(Replay, BlowUpEndsTheRunWithAStatus) {
    ExtractionProblem p = peg(0.5);
    SimOptions so;
    so.blowupSpeed = 1e-3;
    const ReplayResult r = replayPath(p, {at(0, 0, 0), at(0, 0, 22)}, {}, so);
    EXPECT_EQ(r.status, "simulation-blew-up-energy");
    EXPECT_FALSE(r.physical);
    EXPECT_LT(r.steps, 10u);
}

TEST(Replay, TracksTheOrientationOfATurningReferencePath) {
    // The key is turned 90 deg, then pulled: the servo's torque follows the turn and the replay says how
    // closely (orientation error) and how far the reference turns.
    const assets::Scenario s = assets::makeScenario("key-lock");
    ProblemOptions o;
    o.rotation = true;
    ExtractionProblem p = makeProblem(s.scene, o);
    const ReplayResult r = replayPath(p, s.referencePoses);
    EXPECT_TRUE(r.physical) << "err " << r.maxTrackingError << " depth " << r.maxPenetration << " status " << r.status;
    EXPECT_NEAR(r.referenceTurn, 0.5 * M_PI, 1e-9);
    EXPECT_GT(r.maxOrientationError, 0.0);
    EXPECT_LE(r.maxOrientationError * p.scene->movingRadius(), r.maxTrackingError + 1e-12);
    EXPECT_LT(r.finalOrientationError, 1e-2);
    EXPECT_NEAR(r.finalPose.rotation.angularDistance(Eigen::Quaterniond::Identity()), 0.5 * M_PI, 1e-2);
    // Without the servo's rotation (the same path in R^3 is rejected as a path; replayed with the
    // rotation dropped) the key hits the face plate: not physical.
    std::vector<Pose> flat;
    for (const auto& q : s.referencePoses) flat.push_back(at(q.translation.x(), q.translation.y(), q.translation.z()));
    EXPECT_FALSE(replayPath(makeProblem(s.scene), flat).physical);
}
TEST(Replay, ALugPassesALedgeAtTheClearance) {
    // bayonet: after the push the lugs turn under the groove's ceiling (gap c) and rise past its edges
    // (gap c). Bullet's default contact breaking threshold (0.02 L, here 0.75 mm) kept contact points of
    // ledges the lug had left and stopped it there (1.5 deg into the turn); SimOptions::breakingFraction
    // drops them at 10 tolerances.
    const assets::Scenario s = assets::makeScenario("bayonet");
    ProblemOptions o;
    o.rotation = true;
    ExtractionProblem p = makeProblem(s.scene, o);
    const ReplayResult r = replayPath(p, s.referencePoses);
    EXPECT_TRUE(r.physical) << "err " << r.maxTrackingError << " orientation " << r.maxOrientationError;
    SimOptions bulletDefault;
    bulletDefault.breakingFraction = 0.0;
    bulletDefault.clearSkipFactor = 0.0;  // a step proven clear drops stale points too (see the test below)
    EXPECT_FALSE(replayPath(p, s.referencePoses, {}, bulletDefault).followed);
}

TEST(Replay, ATightPassageIsReplayedAtMostATolerancePerStep) {
    // bayonet at 0.05 mm (tolerance 0.005): the path mabrrt planned (seed 1) pushes to 0.01 above the groove's
    // floor and turns there. At the default 5e-4 L a step (2.5 tolerances) Bullet's contacts pushed the lug 0.067
    // mm off where it crossed the seams of the socket's pieces (follow tolerance 0.025); one tolerance a step follows.
    const assets::Scenario s = assets::makeScenario("bayonet", 0.05);
    ProblemOptions o;
    o.rotation = true;
    ExtractionProblem p = makeProblem(s.scene, o);
    const Eigen::Quaterniond turned(0.93870374560969805, 0, 0, -0.34472493089175205);
    const std::vector<Pose> path{at(0, 0, 0), at(0, 0, -2.04), Pose{Eigen::Vector3d(0, 0, -2.04), turned},
                                 Pose{Eigen::Vector3d(0, 0, 19.2), turned}};
    const ReplayResult r = replayPath(p, path);
    EXPECT_TRUE(r.physical) << "err " << r.maxTrackingError << " of " << r.followTolerance;
    ReplayOptions uncapped;
    uncapped.maxStepTolerances = 0.0;
    const ReplayResult fast = replayPath(p, path, uncapped);
    EXPECT_FALSE(fast.followed) << "err " << fast.maxTrackingError;
    EXPECT_LT(fast.steps, r.steps);
}

namespace {
/// A 6 x 6 x 4 box resting on a floor of surface triangles (a 60 x 20 grid of 1.5-unit cells, diagonals
/// alternating), both turned by `turn`: the slide crosses ~100 seams of the floor.
ExtractionProblem boxOnTriangleFloor(const Eigen::Quaterniond& turn) {
    auto scene = std::make_shared<Scene>();
    auto turned = [&](double x, double y, double z) -> Eigen::Vector3d { return turn * Eigen::Vector3d(x, y, z); };
    Part box;
    box.name = "box";
    box.mesh = boxMesh({-3, -3, 0}, {3, 3, 4});
    for (auto& v : box.mesh.vertices) v = turn * v;
    box.pieces.push_back(ConvexPiece::fromMesh(box.mesh));
    Part floor;
    floor.name = "floor";
    const double cell = 1.5;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 14; ++j) {
            const double x0 = -10 + i * cell, y0 = -10.5 + j * cell, x1 = x0 + cell, y1 = y0 + cell;
            const int n = static_cast<int>(floor.mesh.vertices.size());
            for (const auto& p : {turned(x0, y0, 0), turned(x1, y0, 0), turned(x1, y1, 0), turned(x0, y1, 0)})
                floor.mesh.vertices.push_back(p);
            if ((i + j) % 2) floor.mesh.triangles.push_back({n, n + 1, n + 2}), floor.mesh.triangles.push_back({n, n + 2, n + 3});
            else floor.mesh.triangles.push_back({n, n + 1, n + 3}), floor.mesh.triangles.push_back({n + 1, n + 2, n + 3});
        }
    for (const auto& t : floor.mesh.triangles)
        floor.pieces.push_back(ConvexPiece::fromTriangle(floor.mesh.vertices[t[0]], floor.mesh.vertices[t[1]],
                                                         floor.mesh.vertices[t[2]]));
    scene->parts = {box, floor};
    scene->penetrationTolerance = 0.01;
    return makeProblem(scene);
}
}  // namespace

TEST(Replay, SlidesAcrossTheSeamsOfASurfaceMesh) {
    // A box slid along a floor of surface pieces (an exported open shell): the seams between its triangles are
    // not walls. As flat hulls each seam pushes back (Bullet's internal-edge problem) and the box falls behind.
    const Eigen::Quaterniond turns[] = {Eigen::Quaterniond::Identity(),
                                        Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0.5).normalized()))};
    for (const auto& turn : turns) {
        ExtractionProblem p = boxOnTriangleFloor(turn);
        auto along = [&](double x, double y, double z) {
            const Eigen::Vector3d t = turn * Eigen::Vector3d(x, y, z);
            return at(t.x(), t.y(), t.z());
        };
        const std::vector<Pose> path = {along(0, 0, 0), along(36, 4, 0), along(36, 4, 60)};
        ReplayResult meshes = replayPath(p, path);
        EXPECT_TRUE(meshes.physical) << meshes.status << " followed " << meshes.followed << " separated "
                                     << meshes.separated << " tracking error " << meshes.maxTrackingError << " of " << meshes.followTolerance
                                     << ", depth " << meshes.maxPenetration;
        EXPECT_GT(meshes.contactSteps, 100) << "the box must slide in contact for the test to mean anything";
        SimOptions flat;
        flat.surfaceMeshes = false;
        ReplayResult hulls = replayPath(p, path, {}, flat);
        EXPECT_LT(meshes.maxTrackingError, 0.1 * meshes.followTolerance);  // as on a single flat face
        EXPECT_GT(hulls.maxTrackingError, 5.0 * meshes.maxTrackingError);  // the seams' push-back, without the fix
        std::printf("surface mesh: tracking error %.3g, flat hulls: %.3g (follow tolerance %.3g)\n",
                    meshes.maxTrackingError, hulls.maxTrackingError, meshes.followTolerance);
    }
}
