// The Bullet world: stiff frictionless contact at fine clearances, scale invariance, blow-up detection.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "assets/PegInBore.h"
#include "core/DisassembledGoal.h"
#include "sim/SimWorld.h"

using namespace unbolt;
using namespace unbolt::sim;

namespace {
ExtractionProblem peg(double clearance, double unit = 1.0, bool rotation = false) {
    assets::PegInBoreOptions o;
    o.clearance = clearance;
    o.boreLength = 10.0;
    o.unit = unit;
    ProblemOptions po;
    po.rotation = rotation;
    return makeProblem(assets::makePegInBore(o), po);
}
}  // namespace

TEST(SimWorld, PushedIntoTheBoreWallDoesNotSinkAtFineClearance) {
    ExtractionProblem p = peg(0.05);
    SimWorld world(p);
    world.reset(Pose{});
    const Eigen::Vector3d force(world.pushForce(), 0, 0);
    double deepest = 0.0;
    for (int k = 0; k < 3 * world.options().frameSkip; ++k) {
        ASSERT_EQ(world.step(force), SimStatus::Ok);
        deepest = std::max(deepest, p.checker->penetrationDepth(world.pose()));
    }
    const Pose end = world.pose();
    EXPECT_GT(end.translation.x(), 0.5 * 0.05);  // it did move across the clearance ...
    EXPECT_LT(end.translation.x(), 0.05 + p.tolerance);  // ... and stopped at the wall
    EXPECT_LE(deepest, p.tolerance);
    // Faceted bore (32 flats): the contact normals of neighbouring flats may nudge it sideways, within the gap.
    EXPECT_NEAR(end.translation.y(), 0.0, 0.05);
    EXPECT_NEAR(end.translation.z(), 0.0, 1e-6);
}

TEST(SimWorld, ObliquePushSlidesAlongTheBoreAndOut) {
    ExtractionProblem p = peg(0.05);
    SimWorld world(p);
    world.reset(Pose{});
    const Eigen::Vector3d force = world.pushForce() * Eigen::Vector3d(0.6, 0.0, 0.8);
    const auto* goal = dynamic_cast<const DisassembledGoal*>(p.pdef->getGoal().get());
    double deepest = 0.0;
    int frames = 0;
    while (!goal->isDisassembled(world.pose()) && frames < 40) {
        for (int k = 0; k < world.options().frameSkip; ++k) {
            ASSERT_EQ(world.step(force), SimStatus::Ok);
            deepest = std::max(deepest, p.checker->penetrationDepth(world.pose()));
        }
        ++frames;
    }
    EXPECT_TRUE(goal->isDisassembled(world.pose())) << "after " << frames << " frames";
    EXPECT_LE(deepest, p.tolerance);
}

TEST(SimWorld, FrameMovesPushFractionOfLInFreeSpaceAndRecordsValidPoses) {
    ExtractionProblem p = peg(0.5);
    SimWorld world(p);
    world.reset(Pose{});
    const FrameResult f = world.frame(Eigen::Vector3d(0, 0, world.pushForce()));
    ASSERT_EQ(f.status, SimStatus::Ok);
    ASSERT_FALSE(f.poses.empty());
    EXPECT_FALSE(f.invalid);
    EXPECT_NEAR(f.poses.back().translation.z(), world.options().pushFraction * p.scale, 0.02 * world.options().pushFraction * p.scale);
    for (std::size_t i = 1; i < f.poses.size(); ++i)
        EXPECT_LE((f.poses[i].translation - f.poses[i - 1].translation).norm(), 2 * p.motionStep);
}

TEST(SimWorld, MillimetresAndMetresSimulateTheSame) {
    ExtractionProblem mm = peg(0.05, 1.0), m = peg(0.05, 0.001);
    SimWorld a(mm), b(m);
    const Eigen::Vector3d dir(0.3, -0.2, 0.9);
    for (int k = 0; k < 300; ++k) {
        ASSERT_EQ(a.step(a.pushForce() * dir), SimStatus::Ok);
        ASSERT_EQ(b.step(b.pushForce() * dir), SimStatus::Ok);
    }
    // Identical up to rounding, which contacts amplify: contact points are made and dropped within 10
    // tolerances (SimOptions::breakingFraction), so a last-bit difference can add or drop one a step
    // earlier (measured: 4e-6 L apart after 300 steps; a unit error would be off by the tolerance, 1e-4 L).
    EXPECT_NEAR((a.pose().translation / mm.scale - b.pose().translation / m.scale).norm(), 0.0, 2e-5);
    EXPECT_GT(a.pose().translation.z(), 0.0);
}

TEST(SimWorld, SE3TorqueTurnsThePartAndContactsHoldIt) {
    ExtractionProblem p = peg(0.05, 1.0, true);
    SimWorld world(p);
    world.reset(Pose{});
    for (int k = 0; k < 200; ++k) ASSERT_EQ(world.step(Eigen::Vector3d::Zero(), Eigen::Vector3d(world.pushTorque(), 0, 0)), SimStatus::Ok);
    // The peg is captive in the bore: it can only tilt by about clearance / bore length.
    const double angle = world.pose().rotation.angularDistance(Eigen::Quaterniond::Identity());
    EXPECT_GT(angle, 0.0);
    EXPECT_LT(angle, 0.05);
    EXPECT_LE(p.checker->penetrationDepth(world.pose()), 2 * p.tolerance);
}

TEST(SimWorld, BlowUpIsAStatusNotAHang) {
    ExtractionProblem p = peg(0.5);
    {
        SimWorld world(p);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        EXPECT_EQ(world.step(Eigen::Vector3d(nan, 0, 0)), SimStatus::NonFinite);
    }
    {
        SimOptions o;
        o.blowupSpeed = 1e-3;  // L/s: any push "explodes"
        SimWorld world(p, o);
        const FrameResult f = world.frame(Eigen::Vector3d(0, 0, world.pushForce()));
        EXPECT_EQ(f.status, SimStatus::Exploded);
        EXPECT_LT(f.steps, o.frameSkip);
    }
}

TEST(SimWorld, ContinuousCollisionDetectionStopsAFastPartAtTheWall) {
    ExtractionProblem p = peg(0.05);
    SimWorld world(p);
    Pose above;
    above.translation = {12.0, 0.0, 20.0};  // over the solid block, its lower end 5 mm above the top face
    world.reset(above);
    ASSERT_EQ(p.checker->penetrationDepth(above), 0.0);
    // 40 mm per step downwards: without CCD one step would carry the 20 mm peg through the 10 mm block.
    world.setVelocity(Eigen::Vector3d(0, 0, -40.0 / world.options().dt));
    ASSERT_EQ(world.step(Eigen::Vector3d::Zero()), SimStatus::Ok);
    EXPECT_GT(world.pose().translation.z(), 5.0) << "tunnelled into or through the block";
    for (int k = 0; k < 50; ++k) ASSERT_EQ(world.step(Eigen::Vector3d::Zero()), SimStatus::Ok);
    EXPECT_GT(world.pose().translation.z(), 15.0 - p.tolerance);  // resting on the top face, not in it
    EXPECT_LE(p.checker->penetrationDepth(world.pose()), p.tolerance);
}
