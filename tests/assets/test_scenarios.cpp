#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <random>

#include "assets/Scenarios.h"
#include "core/CollisionChecker.h"
#include "core/DisassembledGoal.h"
#include "core/Errors.h"
#include "core/Mesh.h"
#include "core/Problem.h"
#include "tests/assets/Probes.h"

using namespace unbolt;
using namespace unbolt::assets;

namespace {

/// One scenario (default clearance) and its problem, built once per name.
struct Fixture {
    Scenario scenario;
    ExtractionProblem problem;
};

const Fixture& fixture(const std::string& name) {
    static std::map<std::string, Fixture> cache;
    auto it = cache.find(name);
    if (it == cache.end()) {
        Fixture f;
        f.scenario = makeScenario(name);
        f.problem = makeProblem(f.scenario.scene);
        it = cache.emplace(name, std::move(f)).first;
    }
    return it->second;
}

/// Halfway through the narrow passage: the point at arc length passageLength / 2 along the reference
/// path, and the direction of the segment it lies on.
std::pair<Eigen::Vector3d, Eigen::Vector3d> passageMiddle(const Scenario& s) {
    double left = 0.5 * s.passageLength;
    const auto& path = s.referencePath;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const Eigen::Vector3d d = path[i + 1] - path[i];
        if (left <= d.norm() || i + 2 == path.size()) return {path[i] + d.normalized() * left, d.normalized()};
        left -= d.norm();
    }
    return {path.front(), Eigen::Vector3d::UnitX()};
}

/// The scenarios a translation extracts (the rotation ones have their own suite, test_rotation_scenarios.cpp).
std::vector<std::string> names() {
    std::vector<std::string> out;
    for (const auto& info : builtinScenarios())
        if (!info.rotationRequired) out.push_back(info.name);
    return out;
}

class BuiltinScenario : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(Scenarios, RegistryHasTheStraightBendingAndRotationScenarios) {
    const std::vector<std::string> expected = {"socket",     "eye-bolt",  "u-bolt",   "motor-flange",
                                               "gear-reducer", "t-bolt",  "ring-bolt", "cross-pin",
                                               "slide-lift",  "dog-leg",  "snap-fit", "s-bore"};
    EXPECT_EQ(names(), expected);
    std::vector<std::string> rotating;
    for (const auto& info : builtinScenarios())
        if (info.rotationRequired) rotating.push_back(info.name);
    EXPECT_EQ(rotating, (std::vector<std::string>{"bayonet", "nut-bolt", "key-lock", "l-bracket"}));
    for (const auto& info : builtinScenarios()) {
        EXPECT_GT(info.defaultClearance, 0.0);
        EXPECT_LE(info.defaultClearance, info.maxClearance);
        EXPECT_FALSE(info.summary.empty());
    }
}

TEST(Scenarios, UnknownNameThrowsListingTheKnownOnes) {
    try {
        makeScenario("wing-nut");
        FAIL() << "no exception";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("wing-nut"), std::string::npos) << what;
        EXPECT_NE(what.find("unknown"), std::string::npos) << what;
        for (const auto& n : names()) EXPECT_NE(what.find(n), std::string::npos) << what;
    }
}

TEST(Scenarios, BadClearanceThrowsNamingTheLimit) {
    try {
        makeScenario("socket", 0.0);
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not positive"), std::string::npos) << e.what();
    }
    EXPECT_THROW(makeScenario("socket", -0.1), InputError);
    try {
        makeScenario("cross-pin", 0.8);
        FAIL() << "no exception";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("limit of 0.5 mm"), std::string::npos) << what;
    }
    EXPECT_NO_THROW(makeScenario("cross-pin", 0.5));
}

TEST(Scenarios, ClearanceParameterWidensThePassage) {
    const Scenario tight = makeScenario("eye-bolt", 0.1);
    const Scenario loose = makeScenario("eye-bolt", 0.5);
    EXPECT_DOUBLE_EQ(loose.clearance, 0.5);
    CollisionChecker a(tight.scene, *tight.scene->penetrationTolerance);
    CollisionChecker b(loose.scene, *loose.scene->penetrationTolerance);
    EXPECT_FALSE(a.isValid(at(Eigen::Vector3d(0.3, 0, 10))));
    EXPECT_TRUE(b.isValid(at(Eigen::Vector3d(0.3, 0, 10))));
}

TEST_P(BuiltinScenario, PartsAreClosedAndPiecesConvex) {
    const Scene& scene = *fixture(GetParam()).scenario.scene;
    EXPECT_NO_THROW(scene.validate());
    ASSERT_GE(scene.parts.size(), 2u);
    for (const auto& part : scene.parts) {
        EXPECT_EQ(countOpenEdges(part.mesh), 0u) << part.name;
        EXPECT_GT(part.mesh.signedVolume(), 0.0) << part.name;
        EXPECT_FALSE(part.decomposed);
        EXPECT_LE(part.pieces.size(), 400u) << part.name;
        for (const auto& piece : part.pieces) {
            Mesh m = piece.toMesh();
            ASSERT_EQ(countOpenEdges(m), 0u) << part.name;
            ASSERT_TRUE(isConvex(m, 1e-7)) << part.name;
        }
    }
    EXPECT_GT(scene.thinnestPiece(), 0.2) << "thin pieces slow the motion validator";
}

TEST_P(BuiltinScenario, StartIsValid) {
    const Fixture& f = fixture(GetParam());
    EXPECT_EQ(f.problem.startStatus, StartStatus::Valid)
        << toString(f.problem.startStatus) << " depth " << f.problem.startDepth;
}

TEST_P(BuiltinScenario, ReferencePathIsCollisionFreeAndEndsDisassembled) {
    const Fixture& f = fixture(GetParam());
    const auto& path = f.scenario.referencePath;
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.front(), Eigen::Vector3d::Zero());
    const auto hit = firstCollision(*f.problem.checker, path, f.scenario.clearance / 4);
    EXPECT_FALSE(hit.has_value()) << "collides at " << hit->transpose() << " depth "
                                  << f.problem.checker->penetrationDepth(at(*hit));
    // OMPL's motion validator (core's, steps of at most half the thinnest piece) agrees segment by segment.
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        ompl::base::State* a = f.problem.si->allocState();
        ompl::base::State* b = f.problem.si->allocState();
        f.problem.setState(a, at(path[i]));
        f.problem.setState(b, at(path[i + 1]));
        EXPECT_TRUE(f.problem.si->checkMotion(a, b)) << "segment " << i;
        f.problem.si->freeState(a);
        f.problem.si->freeState(b);
    }
    ompl::base::State* end = f.problem.si->allocState();
    f.problem.setState(end, at(path.back()));
    EXPECT_TRUE(f.problem.pdef->getGoal()->isSatisfied(end));
    // The start is not in the goal, and neither is the end of the narrow passage.
    ompl::base::State* s = f.problem.si->allocState();
    f.problem.setState(s, at(Eigen::Vector3d::Zero()));
    EXPECT_FALSE(f.problem.pdef->getGoal()->isSatisfied(s));
    f.problem.si->freeState(s);
    f.problem.si->freeState(end);
}

TEST_P(BuiltinScenario, NarrowestGapAtTheStartIsTheStatedClearance) {
    const Fixture& f = fixture(GetParam());
    const double gap = f.problem.checker->signedDistance(Pose{}, 5.0);
    EXPECT_NEAR(gap, f.scenario.clearance, 1e-3 * f.scenario.clearance);
}

TEST_P(BuiltinScenario, HalfTheClearanceSidewaysIsStillFree) {
    const Fixture& f = fixture(GetParam());
    const auto [middle, d] = passageMiddle(f.scenario);
    const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);
    for (const Eigen::Vector3d& side : {u, Eigen::Vector3d(-u), v, Eigen::Vector3d(-v), Eigen::Vector3d((u + v).normalized())}) {
        const Eigen::Vector3d mid = middle + 0.5 * f.scenario.clearance * side;
        EXPECT_TRUE(f.problem.checker->isValid(at(mid))) << "shift " << side.transpose();
    }
}

TEST_P(BuiltinScenario, ExtremeClearancesKeepTheGeometrySound) {
    const ScenarioInfo* info = scenarioInfo(GetParam());
    ASSERT_NE(info, nullptr);
    for (double c : {0.2 * info->defaultClearance, info->maxClearance}) {
        const Scenario s = makeScenario(info->name, c);
        const ExtractionProblem p = makeProblem(s.scene);
        EXPECT_EQ(p.startStatus, StartStatus::Valid) << "clearance " << c;
        EXPECT_NEAR(p.checker->signedDistance(Pose{}, 5.0), c, 1e-3 * c) << "clearance " << c;
        // Reference path free (checked every 0.05 mm; at the tight clearance every c), end disassembled.
        EXPECT_FALSE(firstCollision(*p.checker, s.referencePath, std::min(0.05, c)).has_value()) << "clearance " << c;
        ompl::base::State* end = p.si->allocState();
        p.setState(end, at(s.referencePath.back()));
        EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(end)) << "clearance " << c;
        p.si->freeState(end);
    }
}

TEST_P(BuiltinScenario, ShiftedSidewaysByTwiceTheClearanceCollides) {
    const Fixture& f = fixture(GetParam());
    const auto& path = f.scenario.referencePath;
    const auto [middle, d] = passageMiddle(f.scenario);
    const Eigen::Vector3d u = d.unitOrthogonal(), v = d.cross(u);
    const double c = f.scenario.clearance;
    for (const Eigen::Vector3d& side : {u, Eigen::Vector3d(-u), v, Eigen::Vector3d(-v)}) {
        // Halfway through the narrow passage, shifted sideways: in collision.
        const Eigen::Vector3d mid = middle + 2.0 * c * side;
        EXPECT_FALSE(f.problem.checker->isValid(at(mid))) << "shift " << side.transpose();
        // And the whole shifted path is not collision-free.
        std::vector<Eigen::Vector3d> shifted;
        for (const auto& p : path) shifted.push_back(p + 2.0 * c * side);
        EXPECT_TRUE(firstCollision(*f.problem.checker, shifted, c / 4).has_value()) << "shift " << side.transpose();
    }
}

/// Fraction of valid translations among `samples` uniform ones in the ball of `radius` about the start.
double validFraction(const CollisionChecker& checker, double radius, int samples, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int valid = 0;
    for (int i = 0; i < samples; ++i) {
        Eigen::Vector3d dir(gauss(rng), gauss(rng), gauss(rng));
        dir.normalize();
        valid += checker.isValid(at(dir * radius * std::cbrt(unit(rng)))) ? 1 : 0;
    }
    return static_cast<double>(valid) / samples;
}

/// Radius of the neighbourhood in which the part is still engaged: half the smaller of the narrow
/// passage's length and the moving part's smallest extent. (A ball of a whole part length reaches the
/// free space above or beside most of these assemblies: the eye bolt moved sideways by 24 mm stands
/// beside its block, the cross pin moved 13 mm along y is beside the tube; those states are valid but
/// unreachable except through the passage.)
double engagedRadius(const Scenario& s) {
    return 0.5 * std::min(s.passageLength, s.scene->moving().bounds().size().minCoeff());
}

TEST_P(BuiltinScenario, FewUniformSamplesNearTheStartAreValid) {
    const Fixture& f = fixture(GetParam());
    const double radius = engagedRadius(f.scenario);
    ASSERT_GT(radius, 10.0 * f.scenario.clearance);
    const double fraction = validFraction(*f.problem.checker, radius, 20000, 20240611u);
    RecordProperty("valid_fraction", std::to_string(fraction));
    EXPECT_LT(fraction, 0.01) << fraction << " valid within " << radius << " mm";
}

INSTANTIATE_TEST_SUITE_P(All, BuiltinScenario, ::testing::ValuesIn(names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return testName(info.param); });

// ---- scenario-specific semantics ------------------------------------------------------------

namespace {
std::shared_ptr<Scene> subScene(const Scene& scene, const std::vector<std::string>& partNames) {
    auto sub = std::make_shared<Scene>();
    sub->name = scene.name + "-sub";
    for (const auto& n : partNames)
        for (const auto& p : scene.parts)
            if (p.name == n) sub->parts.push_back(p);
    return sub;
}
}  // namespace

TEST(ScenarioSemantics, GearsAreInMeshWithTheirBacklash) {
    const Scenario s = makeScenario("gear-reducer");
    auto pair = subScene(*s.scene, {"gear", "fixed-gear"});
    ASSERT_EQ(pair->parts.size(), 2u);
    CollisionChecker checker(pair, 0.005);
    // Normal flank gap ~ backlash / 2 * cos(20 deg) = 0.094 (a little more: the polygonal flanks lie
    // inside the involutes).
    const double gap = checker.signedDistance(Pose{}, 5.0);
    EXPECT_GT(gap, 0.08);
    EXPECT_LT(gap, 0.15);
    // Turning is impossible for a translating part, but sliding tangentially by more than the backlash
    // share jams the teeth, and so does pushing the gears together.
    EXPECT_TRUE(checker.isValid(at(Eigen::Vector3d(0, 0.05, 0))));
    EXPECT_FALSE(checker.isValid(at(Eigen::Vector3d(0, 0.3, 0))));
    EXPECT_FALSE(checker.isValid(at(Eigen::Vector3d(0, -0.3, 0))));
    EXPECT_FALSE(checker.isValid(at(Eigen::Vector3d(0.6, 0, 0))));
    // Sliding along the teeth (the axis) is free.
    EXPECT_TRUE(checker.isValid(at(Eigen::Vector3d(0, 0, 6))));
}

TEST(ScenarioSemantics, TBoltLeavesThroughTheOpenEndOnly) {
    const Scenario s = makeScenario("t-bolt");
    ExtractionProblem p = makeProblem(s.scene);
    EXPECT_TRUE(firstCollision(*p.checker, {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, -56, 0)}, 0.05).has_value());
    EXPECT_FALSE(firstCollision(*p.checker, {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, -44, 0)}, 0.05).has_value());
    // Straight up is blocked by the lips, sideways by the channel walls.
    EXPECT_FALSE(p.checker->isValid(at(Eigen::Vector3d(0, 0, 1))));
    EXPECT_FALSE(p.checker->isValid(at(Eigen::Vector3d(1, 0, 0))));
}

TEST(ScenarioSemantics, UBoltCannotEscapeSidewaysPastThePipe) {
    const Scenario s = makeScenario("u-bolt");
    ExtractionProblem p = makeProblem(s.scene);
    const Eigen::Vector3d lifted = s.referencePath[1];  // legs out of the plate, beside the pipe
    EXPECT_TRUE(p.checker->isValid(at(lifted)));
    EXPECT_FALSE(p.checker->isValid(at(lifted + Eigen::Vector3d(1, 0, 0))));
    EXPECT_FALSE(p.checker->isValid(at(lifted + Eigen::Vector3d(-1, 0, 0))));
    // Downwards the bend sits on the pipe.
    EXPECT_FALSE(p.checker->isValid(at(Eigen::Vector3d(0, 0, -0.5))));
}

TEST(ScenarioSemantics, CrossPinIsOpenBothWays) {
    const Scenario s = makeScenario("cross-pin");
    ExtractionProblem p = makeProblem(s.scene);
    const std::vector<Eigen::Vector3d> down = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -31)};
    EXPECT_FALSE(firstCollision(*p.checker, down, 0.05).has_value());
    ompl::base::State* end = p.si->allocState();
    p.setState(end, at(down.back()));
    EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(end));
    p.si->freeState(end);
}

TEST(ScenarioSemantics, EyeAndRingStopTheBoltGoingDown) {
    for (const char* name : {"eye-bolt", "ring-bolt", "socket"}) {
        const Scenario s = makeScenario(name);
        CollisionChecker checker(s.scene, *s.scene->penetrationTolerance);
        EXPECT_FALSE(checker.isValid(at(Eigen::Vector3d(0, 0, -2 * s.clearance)))) << name;
    }
}

// ---- the bending scenarios: no straight translation extracts the part ------------------------

namespace {

const std::vector<std::string> kBending = {"slide-lift", "dog-leg", "snap-fit", "s-bore"};

class BendingScenario : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(BendingScenarios, AreRegistered) {
    const auto all = names();
    for (const auto& n : kBending) EXPECT_NE(std::find(all.begin(), all.end(), n), all.end()) << n;
}

TEST_P(BendingScenario, NoStraightProbeExtractsThePart) {
    const Fixture& f = fixture(GetParam());
    const Scene& scene = *f.scenario.scene;
    const auto dirs = probeDirections(scene, 20261215u);
    ASSERT_GE(dirs.size(), 506u);  // the sphere plus at least the six box normals
    const double reach = 2.0 * scene.scale();
    for (const auto& d : dirs)
        ASSERT_FALSE(straightProbeExtracts(f.problem, d, reach, 0.25 * f.scenario.clearance))
            << "a straight translation along " << d.transpose() << " extracts the part";
    // The reference path's first leg is free, and it ends against a wall before the part is out.
    const Eigen::Vector3d leg = f.scenario.referencePath[1] - f.scenario.referencePath[0];
    EXPECT_FALSE(firstCollision(*f.problem.checker, f.scenario.referencePath, 0.25 * f.scenario.clearance).has_value());
    EXPECT_TRUE(firstCollision(*f.problem.checker, {Eigen::Vector3d::Zero(), leg.normalized() * reach}, 0.05).has_value());
}

TEST(BendingScenarios, TheProbeExtractsFromAStraightPull) {
    // Control: on straight pulls the same probe along the reference direction succeeds.
    for (const char* name : {"t-bolt", "socket", "cross-pin"}) {
        const Fixture& f = fixture(name);
        const Eigen::Vector3d d = (f.scenario.referencePath[1] - f.scenario.referencePath[0]).normalized();
        EXPECT_TRUE(straightProbeExtracts(f.problem, d, 2.0 * f.scenario.scene->scale(), 0.25 * f.scenario.clearance))
            << name;
    }
}

INSTANTIATE_TEST_SUITE_P(Bending, BendingScenario, ::testing::ValuesIn(kBending),
                         [](const ::testing::TestParamInfo<std::string>& info) { return testName(info.param); });

TEST(ScenarioSemantics, SnapFitSlidesOnlyWhenPressedIn) {
    const Scenario s = makeScenario("snap-fit");
    ExtractionProblem p = makeProblem(s.scene);
    // Sliding at the assembled height, or pressed only 2 mm, jams the head under the catch.
    EXPECT_TRUE(firstCollision(*p.checker, {Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 0, 0)}, 0.05).has_value());
    EXPECT_FALSE(p.checker->isValid(at(Eigen::Vector3d(3, 0, -2))));
    // Pressed the full 3 mm it slides; pulling straight out is blocked by the catch.
    EXPECT_TRUE(p.checker->isValid(at(Eigen::Vector3d(3, 0, -3))));
    EXPECT_FALSE(p.checker->isValid(at(Eigen::Vector3d(0, 0, 0.3))));
}

TEST(ScenarioSemantics, DogLegAndSBoreTurnBackOnlyThroughTheirBends) {
    // s-bore: the second leg runs back above the first one; the wall between is solid.
    const Scenario s = makeScenario("s-bore");
    ExtractionProblem p = makeProblem(s.scene);
    EXPECT_TRUE(p.checker->isValid(at(Eigen::Vector3d(20, 0, 14))));
    EXPECT_FALSE(p.checker->isValid(at(Eigen::Vector3d(20, 0, 7))));
    const Scenario d = makeScenario("dog-leg");
    ExtractionProblem q = makeProblem(d.scene);
    EXPECT_TRUE(q.checker->isValid(at(Eigen::Vector3d(60, 0, 16))));
    EXPECT_FALSE(q.checker->isValid(at(Eigen::Vector3d(60, 0, 0))));
}
