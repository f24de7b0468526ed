#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <random>

#include "core/DisassembledGoal.h"
#include "core/Errors.h"
#include "core/Problem.h"
#include "tests/core/TestGeometry.h"

using unbolt::test::at;
using namespace unbolt;
using unbolt::test::boxPart;
using unbolt::test::twoPartScene;

namespace {
const DisassembledGoal& goalOf(const ExtractionProblem& p) {
    return *std::static_pointer_cast<DisassembledGoal>(p.pdef->getGoal());
}
// A cube resting in a cup-like fixture (bottom + four walls), so the start is "assembled".
std::shared_ptr<Scene> cubeInCup() {
    auto scene = std::make_shared<Scene>();
    scene->name = "cup";
    scene->parts.push_back(boxPart("cube", {-1, -1, 0}, {1, 1, 2}));
    Part cup;
    cup.name = "cup";
    cup.source = "test";
    const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boxes = {
        {{-2, -2, -1}, {2, 2, 0}}, {{-2, -2, 0}, {-1.1, 2, 2}}, {{1.1, -2, 0}, {2, 2, 2}},
        {{-1.1, -2, 0}, {1.1, -1.1, 2}}, {{-1.1, 1.1, 0}, {1.1, 2, 2}}};
    for (const auto& [lo, hi] : boxes) {
        Mesh m = test::boxMesh(lo, hi);
        cup.pieces.push_back(ConvexPiece::fromMesh(m));
        cup.mesh.append(m);
    }
    scene->parts.push_back(std::move(cup));
    return scene;
}
}  // namespace

TEST(DisassembledGoal, SeparatedTouchingAndNestedBoxes) {
    // Fixed: a thin diagonal rod spanning a big box; its hull is the rod, its bounding box is large.
    auto scene = std::make_shared<Scene>();
    scene->parts.push_back(boxPart("m", {0, 0, 0}, {1, 1, 1}));
    Part rod;
    rod.name = "rod";
    std::vector<Eigen::Vector3d> pts;
    for (double d : {-0.2, 0.2})
        for (double z : {-2.0, 2.0}) {
            pts.emplace_back(10 + d, 10 - d, z);
            pts.emplace_back(20 + d, 20 - d, z);
        }
    rod.pieces.push_back(ConvexPiece::fromPoints(pts));
    rod.mesh = rod.pieces[0].toMesh();
    scene->parts.push_back(rod);
    ExtractionProblem p = makeProblem(scene);
    const auto& goal = goalOf(p);
    // Far away from the rod and its box: separated.
    EXPECT_TRUE(goal.isDisassembled(at(-5, -5, 0)));
    // Inside the rod's bounding box, clear of the rod's hull: the box nesting keeps it "assembled".
    EXPECT_FALSE(goal.isDisassembled(at(17, 11, -0.5)));
    // Touching the rod end face exactly: hulls touch, not separated.
    auto touching = twoPartScene(boxPart("m", {0, 0, 0}, {1, 1, 1}), boxPart("f", {1, 0, 0}, {2, 1, 1}));
    ExtractionProblem pt = makeProblem(touching);
    EXPECT_FALSE(goalOf(pt).isDisassembled(at(0, 0, 0)));
    EXPECT_TRUE(goalOf(pt).isDisassembled(at(-0.01, 0, 0)));
    EXPECT_FALSE(goalOf(pt).isDisassembled(at(0.5, 0, 0)));  // overlapping
}

TEST(DisassembledGoal, EveryFormAgreesWithTheExactBoxVerdictOnRandomTranslations) {
    // Two boxes: the hulls are the boxes, so the exact verdict under translation is "apart along some axis
    // by more than the touching threshold" (nesting is impossible: neither box fits in the other).
    auto scene = twoPartScene(boxPart("m", {0, 0, 0}, {1, 2, 3}), boxPart("f", {-2, -1, -1}, {0, 3, 2.5}));
    ExtractionProblem p = makeProblem(scene, [] { ProblemOptions o; o.penetrationTolerance = 1e-3; return o; }());
    const auto& goal = goalOf(p);
    std::mt19937 gen(7);
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); };
    ompl::base::ScopedState<> s(p.si);
    int in = 0, out = 0;
    for (int i = 0; i < 2000; ++i) {
        const Pose pose = at(uniform(-4, 3), uniform(-4, 5), uniform(-5, 4));
        p.setState(s.get(), pose);
        const Eigen::Vector3d lo = pose.translation, hi = pose.translation + Eigen::Vector3d(1, 2, 3);
        const double apart = std::max({-2 - hi.x(), lo.x() - 0, -1 - hi.y(), lo.y() - 3, -1 - hi.z(), lo.z() - 2.5});
        const bool exact = apart > 1e-9 * p.scale;
        double d = -1;
        bool viaDepth = false;
        const double away = goal.displacementToGoal(s.get(), &viaDepth);
        EXPECT_EQ(goal.isDisassembled(pose), exact) << i;
        EXPECT_EQ(goal.isSatisfied(s.get()), exact) << i;
        EXPECT_EQ(goal.isSatisfied(s.get(), &d), exact) << i;
        EXPECT_EQ(viaDepth, exact) << i;
        EXPECT_EQ(d <= 0, exact) << i;
        // Overlapping boxes: the displacement to the goal is their penetration depth, the smallest overlap.
        if (apart < 0) {
            EXPECT_NEAR(away, -apart, 1e-4) << i;
        }
        (exact ? in : out)++;
    }
    EXPECT_GT(in, 200);
    EXPECT_GT(out, 200);
}

TEST(DisassembledGoal, DisplacementToGoalIsALowerBoundUnderRotation) {
    // The cube in its cup, turned and shifted at random: no pose less than displacementToGoal() of point
    // travel away (translation + radius x angle) is in the goal.
    ExtractionProblem p = makeProblem(cubeInCup(), [] { ProblemOptions o; o.rotation = true; return o; }());
    const auto& goal = goalOf(p);
    const double radius = p.scene->movingRadius();
    std::mt19937 gen(11);
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); };
    auto gaussian = [&] { return std::normal_distribution<double>()(gen); };
    ompl::base::ScopedState<> s(p.si);
    int bounded = 0;
    for (int i = 0; i < 300; ++i) {
        Pose pose = at(uniform(-0.5, 0.5), uniform(-0.5, 0.5), uniform(0, 2.5));
        pose.rotation = Eigen::AngleAxisd(uniform(-0.3, 0.3), Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(uniform(-0.3, 0.3), Eigen::Vector3d::UnitX());
        p.setState(s.get(), pose);
        const double away = goal.displacementToGoal(s.get());
        if (away <= 0) continue;
        ++bounded;
        for (int k = 0; k < 20; ++k) {
            const double share = uniform(0, 1);  // of the bound spent on rotation
            const Eigen::Vector3d dir = Eigen::Vector3d(gaussian(), gaussian(), gaussian()).normalized();
            const Eigen::Vector3d axis = Eigen::Vector3d(gaussian(), gaussian(), gaussian()).normalized();
            Pose q = pose;
            q.translation += 0.99 * away * (1 - share) * dir;
            q.rotation = Eigen::AngleAxisd(0.99 * away * share / radius, axis) * pose.rotation;
            EXPECT_FALSE(goal.isDisassembled(q)) << i << " " << k << " away " << away;
        }
    }
    EXPECT_GT(bounded, 100);
}

TEST(DisassembledGoal, SampledGoalStatesSatisfyTheGoal) {
    ompl::RNG::setSeed(42);
    ExtractionProblem p = makeProblem(cubeInCup());
    auto goal = std::static_pointer_cast<DisassembledGoal>(p.pdef->getGoal());
    ompl::base::ScopedState<> s(p.si);
    for (int i = 0; i < 20; ++i) {
        goal->sampleGoal(s.get());
        EXPECT_TRUE(goal->isSatisfied(s.get()));
        EXPECT_TRUE(p.si->isValid(s.get()));
    }
}

TEST(Problem, CubeInCupStartIsValidAndBoundsFollowTheRule) {
    ExtractionProblem p = makeProblem(cubeInCup());
    EXPECT_EQ(p.startStatus, StartStatus::Valid);
    EXPECT_DOUBLE_EQ(p.scale, 4.0);
    EXPECT_DOUBLE_EQ(p.tolerance, 1e-3 * 4.0);
    const auto& b = p.si->getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getBounds();
    // lower z = (min_fixed - max_moving) - 0.5 size = (-1 - 2) - 1 = -4; upper z = (2 - 0) + 1 = 3.
    EXPECT_DOUBLE_EQ(b.low[2], -4.0);
    EXPECT_DOUBLE_EQ(b.high[2], 3.0);
    EXPECT_DOUBLE_EQ(b.low[0], -2 - 1 - 1.0);
    EXPECT_NE(describe(p).find("start        valid"), std::string::npos);
}

TEST(Problem, PenetratingStartIsReportedWithItsDepthUnlessTheToleranceAllowsIt) {
    // (Faces not coplanar: EPA is unreliable on coincident faces.)
    auto scene = twoPartScene(boxPart("m", {0, 0, 0}, {1, 1, 1}), boxPart("f", {0.9, -1, -1}, {2, 2, 2}));
    ExtractionProblem strict = makeProblem(scene);
    EXPECT_EQ(strict.startStatus, StartStatus::Penetrating);
    EXPECT_NEAR(strict.startDepth, 0.1, 1e-6);
    ProblemOptions adaptive;
    adaptive.adaptiveTolerance = true;
    ExtractionProblem lenient = makeProblem(scene, adaptive);
    EXPECT_EQ(lenient.startStatus, StartStatus::Valid);
    EXPECT_NEAR(lenient.tolerance, 0.1 + 1e-3 * lenient.scale, 1e-6);
    ProblemOptions explicitTol;
    explicitTol.penetrationTolerance = 0.2;
    EXPECT_EQ(makeProblem(scene, explicitTol).startStatus, StartStatus::Valid);
}

TEST(Problem, AlreadySeparatedStartIsReported) {
    auto scene = twoPartScene(boxPart("m", {0, 0, 0}, {1, 1, 1}), boxPart("f", {3, 0, 0}, {4, 1, 1}));
    EXPECT_EQ(makeProblem(scene).startStatus, StartStatus::AlreadySeparated);
}

TEST(Problem, NonPositiveToleranceIsAnInputError) {
    ProblemOptions o;
    o.penetrationTolerance = 0.0;
    try {
        makeProblem(cubeInCup(), o);
        FAIL() << "zero tolerance accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--penetration-tolerance"), std::string::npos);
    }
    o.penetrationTolerance = -1e-3;
    EXPECT_THROW(makeProblem(cubeInCup(), o), InputError);
}

TEST(Problem, Se3SpaceOnRequest) {
    ProblemOptions o;
    o.rotation = true;
    ExtractionProblem p = makeProblem(cubeInCup(), o);
    EXPECT_EQ(p.si->getStateDimension(), 6u);
    ompl::base::ScopedState<> s(p.si);
    Pose pose = at(0, 0, 0.5);
    pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    p.setState(s.get(), pose);
    const Pose back = p.poseOf(s.get());
    EXPECT_TRUE(back.translation.isApprox(pose.translation));
    EXPECT_NEAR(back.rotation.angularDistance(pose.rotation), 0.0, 1e-12);
    // Turning the cube 0.3 rad inside the cup (0.1 clearance) collides.
    EXPECT_FALSE(p.si->isValid(s.get()));
}

namespace {
/// An L of two boxes plus a centred tab, as one mesh: no symmetry at all.
Part lPart() {
    Mesh m = boxMesh({0, 0, 0}, {24, 4, 3});
    m.append(boxMesh({0, 4, 0}, {4, 24, 3}));
    m.append(boxMesh({10, -2, 1}, {13, 0, 2}));
    Part p;
    p.name = "l";
    p.mesh = m;
    p.pieces.push_back(ConvexPiece::fromMesh(boxMesh({0, 0, 0}, {24, 4, 3})));
    p.pieces.push_back(ConvexPiece::fromMesh(boxMesh({0, 4, 0}, {4, 24, 3})));
    p.pieces.push_back(ConvexPiece::fromMesh(boxMesh({10, -2, 1}, {13, 0, 2})));
    return p;
}
/// A seeded rigid transform: a random rotation and an offset of up to `offset` along each axis.
Eigen::Isometry3d randomFrame(std::mt19937& rng, double offset) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.rotate(Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized());
    x.pretranslate(Eigen::Vector3d(u(rng), u(rng), u(rng)) * offset);
    return x;
}
Part moved(const Part& part, const Eigen::Isometry3d& x) {
    Part p = part;
    for (auto& v : p.mesh.vertices) v = x * v;
    for (auto& piece : p.pieces)
        for (auto& q : piece.points) q = x * q;
    return p;
}
}  // namespace

TEST(Scene, RotationCentreMovesWithThePartInAnyFrame) {
    const Part fixed = boxPart("floor", {-50, -50, -10}, {50, 50, -5});
    const auto base = twoPartScene(lPart(), fixed);
    const Eigen::Vector3d c = base->rotationCenter();
    std::mt19937 rng(7);
    for (int k = 0; k < 5; ++k) {
        const Eigen::Isometry3d x = randomFrame(rng, 1000.0);
        const auto turned = twoPartScene(moved(lPart(), x), fixed);
        // The same point of the part, which the axis-aligned box's centre is not.
        EXPECT_LT((turned->rotationCenter() - x * c).norm(), 1e-9 * 1000.0) << "frame " << k;
        EXPECT_GT((turned->moving().bounds().center() - x * base->moving().bounds().center()).norm(), 0.1);
        EXPECT_NEAR(turned->movingRadius(), base->movingRadius(), 1e-9 * 1000.0);
    }
}

TEST(Scene, RotationCentreOfASymmetricPartIsItsCentreOfSymmetry) {
    // A key: blade, round shank and bow, mirror-symmetric about x = 0 and y = 0; its box centre is (0, 0, 0).
    Mesh key = boxMesh({-1.2, -4, -10}, {1.2, 4, -0.5});
    key.append(prismMesh(1.2, -1.0, 7.0, 16));
    key.append(boxMesh({-1.5, -8, 7}, {1.5, 8, 10}));
    Part part;
    part.name = "key";
    part.mesh = key;
    part.pieces.push_back(ConvexPiece::fromMesh(key));
    const Part fixed = boxPart("floor", {-50, -50, -30}, {50, 50, -25});
    const Eigen::Vector3d axisCentre(0, 0, 0);
    std::mt19937 rng(11);
    for (int k = 0; k < 5; ++k) {
        const Eigen::Isometry3d x = randomFrame(rng, 50.0);
        const auto s = twoPartScene(moved(part, x), fixed);
        EXPECT_LT((s->rotationCenter() - x * axisCentre).norm(), 1e-9 * 50.0) << "frame " << k;
    }
}
