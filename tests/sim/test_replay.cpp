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
    EXPECT_FALSE(replayPath(p, s.referencePoses, {}, bulletDefault).followed);
}
