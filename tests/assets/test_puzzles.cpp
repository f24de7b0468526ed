// The twisting puzzles (assets/puzzle_*.cpp): geometry, reference paths on the pieces and on the original
// triangles at the default and the tightest clearance, and that no straight pull, single turn (then a pull) or
// helix from the start extracts the part.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "assets/Primitives.h"
#include "assets/Scenarios.h"
#include "core/AssemblyFolder.h"
#include "core/Errors.h"
#include "core/MeshSoup.h"
#include "core/PathCheck.h"
#include "tests/assets/Probes.h"

using namespace unbolt;
using namespace unbolt::assets;

namespace {

std::vector<std::string> puzzleNames() {
    std::vector<std::string> out;
    for (const auto& info : puzzleScenarios()) out.push_back(info.name);
    return out;
}

struct Fixture {
    Scenario scenario;
    ExtractionProblem problem;  ///< SE(3)
};

ExtractionProblem se3(const Scenario& s) {
    ProblemOptions o;
    o.rotation = true;
    return makeProblem(s.scene, o);
}

const Fixture& fixture(const std::string& name) {
    static std::map<std::string, Fixture> cache;
    if (!cache.count(name)) {
        const Scenario s = makeScenario(name);
        cache.emplace(name, Fixture{s, se3(s)});
    }
    return cache.at(name);
}

class Puzzle : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(Puzzles, AreAFamilyApartFromTheBuiltIns) {
    EXPECT_EQ(puzzleScenarios().size(), puzzleNames().size());
    EXPECT_GE(puzzleScenarios().size(), 3u);
    for (const auto& info : puzzleScenarios()) {
        EXPECT_EQ(scenarioInfo(info.name), nullptr) << info.name << " must not be among the built-ins";
        ASSERT_NE(findScenario(info.name), nullptr);
        EXPECT_EQ(findScenario(info.name)->name, info.name);
        EXPECT_TRUE(info.rotationRequired) << info.name;
        EXPECT_GT(info.tightestClearance, 0.0) << info.name;
        EXPECT_LT(info.tightestClearance, info.defaultClearance) << info.name;
        EXPECT_LE(info.defaultClearance, info.maxClearance) << info.name;
        EXPECT_THROW(makeScenario(info.name, 1.01 * info.maxClearance), InputError);
    }
    EXPECT_NE(findScenario("t-bolt"), nullptr);
    EXPECT_EQ(findScenario("no-such-puzzle"), nullptr);
}

TEST_P(Puzzle, PiecesAreConvexAndTheStartIsValidWithTheClearance) {
    const Fixture& f = fixture(GetParam());
    for (double c : {f.scenario.clearance, findScenario(GetParam())->tightestClearance}) {
        const Scenario s = makeScenario(GetParam(), c);
        const Scene& scene = *s.scene;
        EXPECT_NO_THROW(scene.validate());
        EXPECT_TRUE(scene.rotationAllowed);
        for (const auto& part : scene.parts) {
            EXPECT_EQ(countOpenEdges(part.mesh), 0u) << part.name;
            EXPECT_LE(part.pieces.size(), 400u) << part.name;
            for (const auto& piece : part.pieces) ASSERT_TRUE(isConvex(piece.toMesh(), 1e-7)) << part.name << " " << c;
        }
        EXPECT_GT(scene.thinnestPiece(), 0.2) << "thin pieces slow the motion validator";
        const ExtractionProblem p = se3(s);
        EXPECT_EQ(p.startStatus, StartStatus::Valid) << "clearance " << c << ": " << toString(p.startStatus);
        EXPECT_GE(p.checker->signedDistance(Pose{}, 5.0), c * (1.0 - 1e-3)) << "clearance " << c;
    }
}

TEST_P(Puzzle, ReferencePathHoldsOnPiecesAndTrianglesAtTheDefaultAndTightestClearance) {
    const ScenarioInfo& info = *findScenario(GetParam());
    for (double c : {info.defaultClearance, info.tightestClearance}) {
        const Scenario s = makeScenario(info.name, c);
        const ExtractionProblem p = se3(s);
        const auto& path = s.referencePoses;
        ASSERT_GE(path.size(), 3u);
        EXPECT_TRUE(path.front().translation.isZero());
        EXPECT_GT(maxRotationAngle(path), 0.25 * kPi) << "the path turns";
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
            EXPECT_LT(path[i].rotation.angularDistance(path[i + 1].rotation), 0.9 * kPi) << "segment " << i;
        const PathCheckResult pieces = checkPath(p, path);
        EXPECT_TRUE(pieces.valid) << "clearance " << c << ": segment " << pieces.firstInvalidSegment << " depth "
                                  << pieces.maxDepth;
        EXPECT_TRUE(pieces.endsInGoal) << "clearance " << c;
        const PathCheckResult triangles = checkPathOnTriangles(p, path);
        EXPECT_TRUE(triangles.valid) << "clearance " << c << ": segment " << triangles.firstInvalidSegment << " depth "
                                     << triangles.maxDepth;
        EXPECT_TRUE(triangles.endsInGoal) << "clearance " << c;
    }
}

TEST_P(Puzzle, TheReferencePathIsAsNarrowAsTheClearance) {
    // The narrowest gap along the reference path (sampled every c / 10 of moving-point travel) is the stated
    // clearance: the passage is as tight as the name says, and no looser.
    const Fixture& f = fixture(GetParam());
    const double c = f.scenario.clearance;
    double narrowest = std::numeric_limits<double>::infinity();
    forEachPoseAlong(f.scenario.referencePoses, 0.1 * c, f.scenario.scene->movingRadius(),
                     [&](const Pose& q, std::size_t, double) {
                         narrowest = std::min(narrowest, f.problem.checker->signedDistance(q, 5.0));
                     });
    EXPECT_GE(narrowest, (1.0 - 1e-3) * c);
    EXPECT_LE(narrowest, 1.25 * c);
}

TEST_P(Puzzle, NoStraightPullExtractsThePart) {
    const Fixture& f = fixture(GetParam());
    const auto dirs = probeDirections(*f.scenario.scene, 20261222u);
    const double reach = 2.0 * f.problem.scale, step = 0.25 * f.scenario.clearance;
    for (const auto& d : dirs)
        ASSERT_FALSE(straightProbeExtracts(f.problem, d, reach, step))
            << "a straight pull along " << d.transpose() << " extracts the part";
}

TEST_P(Puzzle, NoSingleTurnThenPullExtractsThePart) {
    // A turn about an axis through the rotation centre (60 axes, both senses, up to 180 deg), then from every
    // 30 deg of it reached collision-free a straight pull in 60 directions.
    const Fixture& f = fixture(GetParam());
    const double c = f.scenario.clearance, radius = f.scenario.scene->movingRadius(), reach = 2.0 * f.problem.scale;
    const double angleStep = 0.25 * c / radius, mark = kPi / 6.0;
    const auto pulls = fibonacciDirections(60, 7u);
    std::size_t turnsTried = 0, pullsTried = 0;
    for (const auto& axis : fibonacciDirections(60, 5u))
        for (double sense : {1.0, -1.0}) {
            const Walk turn = walk(f.problem, [&](double s) { return helixPose(sense * axis, 0.0, s); }, angleStep, kPi);
            ++turnsTried;
            ASSERT_FALSE(turn.extracts) << "a turn about " << (sense * axis).transpose() << " extracts the part";
            for (double a = mark; a <= turn.reached; a += mark) {
                const Pose turned = helixPose(sense * axis, 0.0, a);
                for (const auto& d : pulls) {
                    ++pullsTried;
                    const Walk pull = walk(f.problem, [&](double t) {
                        Pose q = turned;
                        q.translation += t * d;
                        return q;
                    }, 0.25 * c, reach);
                    ASSERT_FALSE(pull.extracts) << "a turn by " << a << " about " << (sense * axis).transpose()
                                                << ", then a pull along " << d.transpose() << ", extracts the part";
                }
            }
        }
    EXPECT_EQ(turnsTried, 120u);
    RecordProperty("pulls_after_turns", static_cast<int>(pullsTried));
}

TEST_P(Puzzle, NoHelixExtractsThePart) {
    // Screws about 60 axes through the rotation centre, both hands, pitches from 0.1 to 20 mm per radian, up to
    // three turns (or 2 L of travel).
    const Fixture& f = fixture(GetParam());
    const double c = f.scenario.clearance, radius = f.scenario.scene->movingRadius(), L = f.problem.scale;
    for (const auto& axis : fibonacciDirections(60, 9u))
        for (double pitch : {0.1, 0.3, 1.0, 3.0, 10.0, 20.0})
            for (double hand : {1.0, -1.0}) {
                const double step = 0.25 * c / (radius + pitch), until = std::min(6.0 * kPi, 2.0 * L / pitch);
                const Walk w = walk(f.problem, [&](double s) { return helixPose(axis, hand * pitch, s); }, step, until);
                ASSERT_FALSE(w.extracts) << "the helix about " << axis.transpose() << " with pitch " << hand * pitch
                                         << " mm/rad extracts the part";
            }
}

TEST_P(Puzzle, ReferencePathWithoutItsTurnsCollides) {
    const Fixture& f = fixture(GetParam());
    EXPECT_FALSE(checkPath(f.problem, withoutTurns(f.scenario.referencePoses)).valid);
}

TEST_P(Puzzle, TheSoupFolderLoadsAsOpenShellsWithAValidStart) {
    // `unbolt export --soup`: one unwelded float32 STL per part, every face twice (both windings), no faces
    // inside a part. It loads back (the loader repairs it) with the start valid, still captive.
    const Fixture& f = fixture(GetParam());
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("unbolt-soup-" + GetParam() + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    exportSoup(*f.scenario.scene, dir);
    for (std::size_t i = 0; i < f.scenario.scene->parts.size(); ++i) {
        const std::filesystem::path stl = dir / (std::to_string(i) + ".stl");
        const Mesh soup = boundarySoup(f.scenario.scene->parts[i]);
        EXPECT_LT(soup.triangles.size(), f.scenario.scene->parts[i].mesh.triangles.size() + 1);
        EXPECT_EQ(std::filesystem::file_size(stl), 84u + 2u * 50u * soup.triangles.size()) << stl;
    }
    LoadOptions options;
    options.cacheNextToMesh = false;
    const auto loaded = loadAssembly(dir, options);
    ASSERT_EQ(loaded->parts.size(), f.scenario.scene->parts.size());
    EXPECT_TRUE(loaded->rotationAllowed);
    std::size_t open = 0;
    for (const auto& part : loaded->parts) open += countOpenEdges(part.mesh);
    EXPECT_GT(open, 0u) << "the pieces' shared faces are gone: the shells are open";
    ProblemOptions o;
    o.rotation = true;
    const ExtractionProblem p = makeProblem(loaded, o);
    EXPECT_EQ(p.startStatus, StartStatus::Valid) << toString(p.startStatus) << " depth " << p.startDepth;
    EXPECT_FALSE(straightProbeExtracts(p, Eigen::Vector3d::UnitZ(), 2.0 * p.scale, 0.25 * f.scenario.clearance));
    std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Puzzles, Puzzle, ::testing::ValuesIn(puzzleNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return testName(info.param); });
