#include <gtest/gtest.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <random>
#include <thread>

#include "core/CollisionChecker.h"
#include "core/Errors.h"
#include "core/Problem.h"
#include "tests/core/TestGeometry.h"

using unbolt::test::at;
using namespace unbolt;
using unbolt::test::boxPart;
using unbolt::test::twoPartScene;


TEST(CollisionChecker, DepthOfOverlappingBoxes) {
    auto scene = twoPartScene(boxPart("m", {0, 0, 0}, {1, 1, 1}), boxPart("f", {1.5, -1, -1}, {3, 2, 2}));
    CollisionChecker checker(scene, 1e-6);
    EXPECT_TRUE(checker.isValid(at(0, 0, 0)));
    EXPECT_DOUBLE_EQ(checker.penetrationDepth(at(0, 0, 0)), 0.0);
    EXPECT_NEAR(checker.penetrationDepth(at(0.8, 0, 0)), 0.3, 1e-6);
    EXPECT_FALSE(checker.isValid(at(0.8, 0, 0)));
    EXPECT_NEAR(checker.signedDistance(at(0, 0, 0), 10.0), 0.5, 1e-6);
    EXPECT_NEAR(checker.signedDistance(at(0.8, 0, 0), 10.0), -0.3, 1e-6);
}

TEST(CollisionChecker, ToleranceSeparatesTouchingFromPenetrating) {
    auto scene = twoPartScene(boxPart("m", {0, 0, 0}, {1, 1, 1}), boxPart("f", {1, -1, -1}, {3, 2, 2}));
    CollisionChecker checker(scene, 0.01);
    EXPECT_TRUE(checker.isValid(at(0.005, 0, 0)));   // 0.005 deep: within tolerance
    EXPECT_FALSE(checker.isValid(at(0.02, 0, 0)));   // 0.02 deep: beyond it
}

TEST(CollisionChecker, RotationTurnsThePartAboutItsCentre) {
    // A 4 x 0.2 x 0.2 bar beside a wall at x = 2.5: turning it 90 degrees about z keeps it clear,
    // while turning it about the origin would swing it into the wall.
    auto scene = twoPartScene(boxPart("bar", {-2, -0.1, -0.1}, {2, 0.1, 0.1}), boxPart("wall", {2.5, -5, -5}, {3, 5, 5}));
    CollisionChecker checker(scene, 1e-6);
    Pose turned;
    turned.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
    EXPECT_TRUE(checker.isValid(turned));
    turned.translation = {1.0, 0, 0};  // the turned bar is 0.2 wide: x in [0.9, 1.1]
    EXPECT_TRUE(checker.isValid(turned));
    Pose shifted = at(0.6, 0, 0);  // unturned bar reaches x = 2.6: inside the wall
    EXPECT_FALSE(checker.isValid(shifted));
}

TEST(CollisionChecker, RejectsNonPositiveTolerance) {
    auto scene = twoPartScene(boxPart("m", {0, 0, 0}, {1, 1, 1}), boxPart("f", {2, 0, 0}, {3, 1, 1}));
    EXPECT_THROW(CollisionChecker(scene, 0.0), InputError);
    EXPECT_THROW(CollisionChecker(scene, -1.0), InputError);
}

TEST(CollisionChecker, ConcurrentQueriesAgreeWithSerialOnes) {
    auto scene = twoPartScene(boxPart("m", {0, 0, 0}, {1, 1, 1}), boxPart("f", {1.2, -1, -1}, {3, 2, 2}));
    CollisionChecker checker(scene, 1e-6);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Pose> poses;
    for (int i = 0; i < 2000; ++i) poses.push_back(at(u(rng), u(rng), u(rng)));
    std::vector<char> serial(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) serial[i] = checker.isValid(poses[i]);
    std::vector<char> parallel(poses.size());
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (std::size_t i = t; i < poses.size(); i += 4) parallel[i] = checker.isValid(poses[i]);
        });
    for (auto& th : threads) th.join();
    EXPECT_EQ(serial, parallel);
    const auto validCount = std::count(serial.begin(), serial.end(), 1);
    EXPECT_GT(validCount, 100);   // both outcomes occur, so the comparison means something
    EXPECT_LT(validCount, 1900);
}

TEST(MotionValidator, CatchesAMotionThroughAOneMillimetreWall) {
    // A 2 mm cube on either side of a 1 mm wall: both ends free, the straight motion crosses the wall.
    auto scene = twoPartScene(boxPart("cube", {-1, -1, -1}, {1, 1, 1}), boxPart("wall", {1.5, -20, -20}, {2.5, 20, 20}));
    ExtractionProblem problem = makeProblem(scene);
    ompl::base::ScopedState<> a(problem.si), b(problem.si);
    problem.setState(a.get(), at(0, 0, 0));
    problem.setState(b.get(), at(4, 0, 0));
    ASSERT_TRUE(problem.si->isValid(a.get()));
    ASSERT_TRUE(problem.si->isValid(b.get()));
    EXPECT_FALSE(problem.si->checkMotion(a.get(), b.get()));
    std::pair<ompl::base::State*, double> last{problem.si->allocState(), 0.0};
    EXPECT_FALSE(problem.si->checkMotion(a.get(), b.get(), last));
    const Pose stop = problem.poseOf(last.first);
    EXPECT_LT(stop.translation.x(), 0.5 + problem.tolerance + 1e-9);  // stops where the cube meets the wall
    EXPECT_GT(stop.translation.x(), 0.5 - 2 * problem.motionStep);
    problem.si->freeState(last.first);
    // A motion alongside the wall is valid.
    problem.setState(b.get(), at(-0.4, 6, 0));
    EXPECT_TRUE(problem.si->checkMotion(a.get(), b.get()));
    EXPECT_LE(problem.motionStep, 0.5 * 1.0 + 1e-12);  // at most half the thinnest piece (the 1 mm wall)
}
