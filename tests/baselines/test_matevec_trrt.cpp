// MateVec-TRRT: mating vectors, the straight probe, and the targetless RRT when the probes fail.
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>

#include "assets/PegInBore.h"
#include "assets/Primitives.h"
#include "assets/Scenarios.h"
#include "baselines/MateVecTrrt.h"
#include "registry/PlannerRegistry.h"
#include "tests/baselines/PlannerTestUtil.h"
#include "core/Problem.h"

using namespace unbolt;
using namespace unbolt::baselines;
namespace ob = ompl::base;
using assets::Vec3;

namespace {

// A T-bolt in a T-slot closed at both ends: the head must slide 26 mm along +y to a pocket where the
// lips are cut away, then lift out along +z. Every straight probe (all mating vectors are axes) is
// blocked: lips above, end caps along y, channel walls along x, base below. Clearance c everywhere.
std::shared_ptr<Scene> tSlotWithPocket(double c) {
    assets::PartBuilder bolt("t-bolt");
    bolt.add(assets::Polytope::box(Vec3(-10, -5, 0), Vec3(10, 5, 6)));  // head
    bolt.add(assets::Polytope::box(Vec3(-3, -3, 6), Vec3(3, 3, 20)));   // shank

    const double wc = 10 + c;  // half channel width
    const double wo = 3 + c;   // half slot opening
    const double hc = 6 + c;   // channel top
    const double top = 12;
    const double y0 = -5 - c, y1 = 45;      // channel ends (end caps beyond)
    const double p0 = 20 - c, p1 = 32 + c;  // pocket: the lips are cut back to the channel width
    assets::PartBuilder rail("rail");
    rail.add(assets::Polytope::box(Vec3(-20, y0, -6), Vec3(20, y1, -c)));  // base
    rail.add(assets::Polytope::box(Vec3(-20, y0, -c), Vec3(-wc, y1, top)));  // walls (up to the top)
    rail.add(assets::Polytope::box(Vec3(wc, y0, -c), Vec3(20, y1, top)));
    for (auto [a, b] : {std::pair{y0, p0}, std::pair{p1, y1}}) {  // lips, except at the pocket
        rail.add(assets::Polytope::box(Vec3(-wc, a, hc), Vec3(-wo, b, top)));
        rail.add(assets::Polytope::box(Vec3(wo, a, hc), Vec3(wc, b, top)));
    }
    rail.add(assets::Polytope::box(Vec3(-20, y0 - 5, -6), Vec3(20, y0, top)));  // end caps
    rail.add(assets::Polytope::box(Vec3(-20, y1, -6), Vec3(20, y1 + 5, top)));

    auto scene = std::make_shared<Scene>();
    scene->name = "t-slot-pocket";
    scene->parts = {bolt.build(), rail.build()};
    scene->penetrationTolerance = c / 10;
    return scene;
}

std::shared_ptr<MateVecTrrt> makePlanner(const ExtractionProblem& p) {
    return std::dynamic_pointer_cast<MateVecTrrt>(test::makePlanner("matevec-trrt", p));
}


}  // namespace

TEST(MatingVectors, BoxesGiveTheSixAxes) {
    auto scene = tSlotWithPocket(1.0);
    const auto vectors = matingVectors(*scene);
    ASSERT_EQ(vectors.size(), 6u);
    for (const auto& v : vectors) {
        EXPECT_NEAR(v.norm(), 1.0, 1e-12);
        EXPECT_NEAR(v.cwiseAbs().maxCoeff(), 1.0, 1e-12);  // an axis
    }
    // numpy.unique order: lexicographic, so -x first.
    EXPECT_NEAR(vectors.front().x(), -1.0, 1e-12);
}

TEST(MatingVectors, NormalsWithinTheMergeAngleAreMerged) {
    assets::PegInBoreOptions o;  // 32-segment peg and bore: side normals 11.25 degrees apart
    auto scene = assets::makePegInBore(o);
    const auto merged = matingVectors(*scene, 0.95);
    const auto all = matingVectors(*scene, 1.0);  // cosine > 1 never: only exact duplicates removed
    EXPECT_LT(merged.size(), all.size());
    for (std::size_t i = 0; i < merged.size(); ++i)
        for (std::size_t j = i + 1; j < merged.size(); ++j) EXPECT_LE(merged[i].dot(merged[j]), 0.95);
    // Every face normal is within the merge angle of a kept vector.
    for (const auto& n : all) {
        double best = -1;
        for (const auto& m : merged) best = std::max(best, m.dot(n));
        EXPECT_GT(best, 0.95 - 1e-12);
    }
    bool up = false, down = false;
    for (const auto& m : merged) {
        up = up || m.z() > 1 - 1e-12;
        down = down || m.z() < -1 + 1e-12;
    }
    EXPECT_TRUE(up && down);
}

TEST(MateVecTrrt, DeclaresItsParameters) {
    ExtractionProblem p = makeProblem(tSlotWithPocket(1.0));
    auto planner = makePlanner(p);
    auto& params = planner->params();
    EXPECT_EQ(params["mating_cosine"].getValue(), "0.95");
    EXPECT_EQ(params["probe_length"].getValue(), "2");
    EXPECT_EQ(params["step"].getValue(), "0.001");
    EXPECT_EQ(params["goal_bias"].getValue(), "0.2");
    EXPECT_EQ(params["bbox_margin"].getValue(), "0.001");
    EXPECT_EQ(params["rotation_probes"].getValue(), "1");
    EXPECT_NEAR(std::stod(params["rotation_step"].getValue()), M_PI / 12, 1e-5);
    EXPECT_NEAR(std::stod(params["probe_angle"].getValue()), M_PI, 1e-5);
}

TEST(MateVecTrrt, InSe3ItProbesTurnsAfterTheStraightProbes) {
    // key-lock: no straight probe leaves (the blade is turned behind the plate); turning about the key's
    // axis by 90 deg, then the straight probe out along it, does. Without the rotation probes the probes fail.
    ompl::RNG::setSeed(5);
    ProblemOptions o;
    o.rotation = true;
    ExtractionProblem p = makeProblem(assets::makeScenario("key-lock").scene, o);
    auto planner = makePlanner(p);
    ASSERT_EQ(planner->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(planner->solvedByProbe());
    EXPECT_GT(planner->rotationProbeSteps(), 0u);
    test::expectValidSolution(p);
    auto path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    ASSERT_GE(path->getStateCount(), 3u);
    const Pose turned = p.poseOf(path->getState(path->getStateCount() - 2));
    EXPECT_NEAR(turned.rotation.angularDistance(Eigen::Quaterniond::Identity()), M_PI / 2, 1e-6);
    EXPECT_TRUE(turned.translation.isZero());

    ExtractionProblem q = makeProblem(assets::makeScenario("key-lock").scene, o);
    auto plain = makePlanner(q);
    plain->setRotationProbes(false);
    plain->solve(ob::PlannerTerminationCondition([&] { return plain->iterations() > 0; }));
    EXPECT_TRUE(plain->probesDone());
    EXPECT_FALSE(plain->solvedByProbe());
    EXPECT_EQ(plain->rotationProbeSteps(), 0u);
}

TEST(MateVecTrrt, SolvesAStraightPegInBoreByItsProbeAlone) {
    ompl::RNG::setSeed(3);
    ExtractionProblem p = makeProblem(assets::makePegInBore({}));  // 0.05 mm clearance, 30 mm bore
    ASSERT_EQ(p.startStatus, StartStatus::Valid);
    auto planner = makePlanner(p);
    ASSERT_EQ(planner->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(planner->solvedByProbe());
    EXPECT_EQ(planner->iterations(), 0u);  // no tree growth
    EXPECT_EQ(planner->treeSize(), 2u);    // the start and the probe's end
    auto path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    EXPECT_EQ(path->getStateCount(), 2u);
    const Eigen::Vector3d end = p.poseOf(path->getState(1)).translation;
    EXPECT_NEAR(std::abs(end.z()), end.norm(), 1e-9);  // straight out along the bore axis
    test::expectValidSolution(p);
    ob::PlannerData data(p.si);
    planner->getPlannerData(data);
    EXPECT_EQ(data.numVertices(), 2u);
}

TEST(MateVecTrrt, SolvesTheBuiltinTBoltByItsProbe) {
    // The built-in t-bolt slides straight out of the open end of its rail: a probe suffices.
    ompl::RNG::setSeed(4);
    ExtractionProblem p = makeProblem(assets::makeScenario("t-bolt").scene);
    auto planner = makePlanner(p);
    ASSERT_EQ(planner->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(planner->solvedByProbe());
    test::expectValidSolution(p);
}

TEST(MateVecTrrt, GrowsItsTreeWhenEveryProbeFails) {
    ompl::RNG::setSeed(7);
    ExtractionProblem p = makeProblem(tSlotWithPocket(1.0));
    ASSERT_EQ(p.startStatus, StartStatus::Valid);
    auto planner = makePlanner(p);
    const ob::PlannerStatus st = planner->solve(60.0);
    EXPECT_TRUE(planner->probesDone());
    EXPECT_FALSE(planner->solvedByProbe());
    ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(planner->iterations(), 0u);
    RecordProperty("iterations", std::to_string(planner->iterations()));
    RecordProperty("tree_size", std::to_string(planner->treeSize()));
    test::expectValidSolution(p);
    // The path goes through the pocket: somewhere the head is 26 mm along +y.
    auto path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    double maxY = 0;
    for (auto* s : path->getStates()) maxY = std::max(maxY, p.poseOf(s).translation.y());
    EXPECT_GT(maxY, 20.0);
}

TEST(MateVecTrrt, RefusesToPlanWithoutAScene) {
    ExtractionProblem p = makeProblem(tSlotWithPocket(1.0));
    EXPECT_ANY_THROW(plannerRegistry().create("matevec-trrt", PlannerContext{p.si, p.scale, nullptr}));
}
