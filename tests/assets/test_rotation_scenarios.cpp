// The built-in scenarios that need rotation: geometry, reference paths (pieces and triangles), and that
// no translation extracts the part.
#include <gtest/gtest.h>

#include <map>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include "assets/Primitives.h"
#include "assets/Scenarios.h"
#include "core/Errors.h"
#include "core/PathCheck.h"
#include "tests/assets/Probes.h"

using namespace unbolt;
using namespace unbolt::assets;

namespace {

const std::vector<std::string> kRotating = {"bayonet", "nut-bolt", "key-lock", "l-bracket"};

struct Fixture {
    Scenario scenario;
    ExtractionProblem se3;  ///< SE(3), as `unbolt plan` builds it for these scenes
    ExtractionProblem r3;   ///< translation only
};

const Fixture& fixture(const std::string& name) {
    static std::map<std::string, Fixture> cache;
    auto it = cache.find(name);
    if (it == cache.end()) {
        Fixture f;
        f.scenario = makeScenario(name);
        ProblemOptions o;
        o.rotation = true;
        f.se3 = makeProblem(f.scenario.scene, o);
        f.r3 = makeProblem(f.scenario.scene);
        it = cache.emplace(name, std::move(f)).first;
    }
    return it->second;
}

class RotationScenario : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(RotationScenarios, AreRegisteredAsRequiringRotation) {
    for (const auto& name : kRotating) {
        const Scenario s = makeScenario(name);
        EXPECT_TRUE(s.rotationRequired) << name;
        EXPECT_TRUE(s.scene->rotationAllowed) << name;
    }
    EXPECT_FALSE(makeScenario("t-bolt").rotationRequired);
    EXPECT_FALSE(makeScenario("t-bolt").scene->rotationAllowed);
    EXPECT_EQ(makeScenario("t-bolt").referencePoses.size(), makeScenario("t-bolt").referencePath.size());
}

TEST_P(RotationScenario, PiecesAreConvexAndNotThin) {
    const Scene& scene = *fixture(GetParam()).scenario.scene;
    EXPECT_NO_THROW(scene.validate());
    std::size_t triangles = 0;
    for (const auto& part : scene.parts) {
        EXPECT_EQ(countOpenEdges(part.mesh), 0u) << part.name;
        EXPECT_GT(part.mesh.signedVolume(), 0.0) << part.name;
        EXPECT_LE(part.pieces.size(), 400u) << part.name;
        triangles += part.mesh.triangles.size();
        for (const auto& piece : part.pieces) ASSERT_TRUE(isConvex(piece.toMesh(), 1e-7)) << part.name;
    }
    EXPECT_LT(triangles, 4000u) << "keep collision fast";
    EXPECT_GT(scene.thinnestPiece(), 0.2) << "thin pieces slow the motion validator";
}

TEST_P(RotationScenario, StartIsValidWithTheStatedClearance) {
    const Fixture& f = fixture(GetParam());
    EXPECT_EQ(f.se3.startStatus, StartStatus::Valid) << toString(f.se3.startStatus) << " depth " << f.se3.startDepth;
    const double gap = f.se3.checker->signedDistance(Pose{}, 5.0), c = f.scenario.clearance;
    EXPECT_GE(gap, c * (1.0 - 1e-3));
    EXPECT_LE(gap, 1.05 * c);
}

TEST_P(RotationScenario, ReferencePathTurnsAndPassesTheFinalChecks) {
    const Fixture& f = fixture(GetParam());
    const auto& path = f.scenario.referencePoses;
    ASSERT_GE(path.size(), 2u);
    EXPECT_TRUE(path.front().translation.isZero());
    EXPECT_NEAR(path.front().rotation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
    EXPECT_GT(maxRotationAngle(path), 5.0 * kPi / 180.0);
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        EXPECT_LT(path[i].rotation.angularDistance(path[i + 1].rotation), 0.9 * kPi) << "segment " << i;
    // `unbolt plan`'s final checks: on the convex pieces, then on the triangle meshes.
    const PathCheckResult pieces = checkPath(f.se3, path);
    EXPECT_TRUE(pieces.valid) << "segment " << pieces.firstInvalidSegment << " depth " << pieces.maxDepth;
    EXPECT_TRUE(pieces.endsInGoal);
    if (GetParam() != "nut-bolt") {
        const PathCheckResult triangles = checkPathOnTriangles(f.se3, path);
        EXPECT_TRUE(triangles.valid) << "segment " << triangles.firstInvalidSegment << " depth " << triangles.maxDepth;
    }
    // OMPL's motion validator agrees segment by segment.
    ompl::base::State* a = f.se3.si->allocState();
    ompl::base::State* b = f.se3.si->allocState();
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        f.se3.setState(a, path[i]);
        f.se3.setState(b, path[i + 1]);
        EXPECT_TRUE(f.se3.si->checkMotion(a, b)) << "segment " << i;
    }
    f.se3.setState(a, path.front());
    EXPECT_FALSE(f.se3.pdef->getGoal()->isSatisfied(a));
    f.se3.si->freeState(a);
    f.se3.si->freeState(b);
}

TEST(RotationScenarios, NutReferencePathPassesTheTriangleCheck) {
    // The triangle verdict walks the 4 turns in steps of the gap (about c + tolerance of travel at radius
    // 16): 18 s at the default 0.1 mm (measured; it passes), 4x fewer poses at the largest clearance.
    const Scenario s = makeScenario("nut-bolt", scenarioInfo("nut-bolt")->maxClearance);
    ProblemOptions o;
    o.rotation = true;
    const ExtractionProblem p = makeProblem(s.scene, o);
    const PathCheckResult triangles = checkPathOnTriangles(p, s.referencePoses);
    EXPECT_TRUE(triangles.valid) << "segment " << triangles.firstInvalidSegment << " depth " << triangles.maxDepth;
    EXPECT_TRUE(triangles.endsInGoal);
}

TEST_P(RotationScenario, TheReferencePathWithoutItsTurnCollides) {
    // The same translations with the rotation left out hit the fixed parts: the turn is needed.
    const Fixture& f = fixture(GetParam());
    EXPECT_FALSE(checkPath(f.r3, withoutTurns(f.scenario.referencePoses)).valid);
}

TEST_P(RotationScenario, NoStraightTranslationExtractsThePart) {
    const Fixture& f = fixture(GetParam());
    const Scene& scene = *f.scenario.scene;
    const auto dirs = probeDirections(scene, 20261215u);
    ASSERT_GE(dirs.size(), 506u);
    const double reach = 2.0 * scene.scale();
    for (const auto& d : dirs)
        ASSERT_FALSE(straightProbeExtracts(f.r3, d, reach, 0.25 * f.scenario.clearance))
            << "a straight translation along " << d.transpose() << " extracts the part";
}

TEST_P(RotationScenario, TranslationOnlyRrtConnectFindsNoPath) {
    // A translation-only planner with a small budget (2,000 iterations, seeded) finds nothing; the
    // planner itself works (it solves socket at 1 mm with the same budget, below).
    const Fixture& f = fixture(GetParam());
    ompl::RNG::setSeed(15);
    auto planner = std::make_shared<ompl::geometric::RRTConnect>(f.r3.si);
    f.r3.pdef->clearSolutionPaths();
    planner->setProblemDefinition(f.r3.pdef);
    planner->setup();
    const auto status = planner->solve(ompl::base::IterationTerminationCondition(2000));
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    f.r3.pdef->clearSolutionPaths();
}

TEST(RotationScenarios, TranslationOnlyRrtConnectSolvesAStraightPull) {
    const Scenario s = makeScenario("socket", 1.0);
    const ExtractionProblem p = makeProblem(s.scene);
    ompl::RNG::setSeed(15);
    auto planner = std::make_shared<ompl::geometric::RRTConnect>(p.si);
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    EXPECT_EQ(planner->solve(ompl::base::IterationTerminationCondition(2000)), ompl::base::PlannerStatus::EXACT_SOLUTION);
}

TEST_P(RotationScenario, ExtremeClearancesKeepTheReferencePathValid) {
    const ScenarioInfo* info = scenarioInfo(GetParam());
    ASSERT_NE(info, nullptr);
    for (double c : {0.2 * info->defaultClearance, info->maxClearance}) {
        const Scenario s = makeScenario(info->name, c);
        ProblemOptions o;
        o.rotation = true;
        const ExtractionProblem p = makeProblem(s.scene, o);
        EXPECT_EQ(p.startStatus, StartStatus::Valid) << "clearance " << c;
        EXPECT_GE(p.checker->signedDistance(Pose{}, 5.0), c * (1.0 - 1e-3)) << "clearance " << c;
        const PathCheckResult check = checkPath(p, s.referencePoses);
        EXPECT_TRUE(check.valid) << "clearance " << c << " segment " << check.firstInvalidSegment;
        EXPECT_TRUE(check.endsInGoal) << "clearance " << c;
    }
}

TEST(RotationScenarios, ClearanceOutsideTheLimitIsAnInputError) {
    EXPECT_THROW(makeScenario("nut-bolt", 0.45), InputError);
    EXPECT_THROW(makeScenario("bayonet", 0.0), InputError);
}

TEST(RotationScenarios, NutIsHeldByItsThreadAndBayonetByItsNotch) {
    const Fixture& nut = fixture("nut-bolt");
    const double c = nut.scenario.clearance;
    // Axial play h + c = 0.35 each way, radial play c; a quarter turn without the rise jams the thread.
    EXPECT_TRUE(nut.r3.checker->isValid(at(Eigen::Vector3d(0, 0, 0.3))));
    EXPECT_FALSE(nut.r3.checker->isValid(at(Eigen::Vector3d(0, 0, 0.5))));
    EXPECT_FALSE(nut.r3.checker->isValid(at(Eigen::Vector3d(2 * c, 0, 0))));
    Pose turned;
    turned.rotation = Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitZ());
    EXPECT_FALSE(nut.se3.checker->isValid(turned));
    turned.translation.z() = 0.75;  // the rise of a quarter turn
    EXPECT_TRUE(nut.se3.checker->isValid(turned));
    // Bayonet: turning in the notch is blocked; pushed 2 mm down it turns.
    const Fixture& bay = fixture("bayonet");
    Pose t;
    t.rotation = Eigen::AngleAxisd(-20.0 * kPi / 180.0, Eigen::Vector3d::UnitZ());
    EXPECT_FALSE(bay.se3.checker->isValid(t));
    t.translation.z() = -2.0;
    EXPECT_TRUE(bay.se3.checker->isValid(t));
}

INSTANTIATE_TEST_SUITE_P(Rotation, RotationScenario, ::testing::ValuesIn(kRotating),
                         [](const ::testing::TestParamInfo<std::string>& info) { return testName(info.param); });
