// bkpiece-fcl and rrtconnect-fcl (baselines/FclReference.h), OMPL.app's setup: they solve an easy built-in with a
// path that holds on the triangles, and a path that their discrete check accepts but the verdict on the
// triangles rejects is reported not solved by `unbolt plan`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include "assets/Scenarios.h"
#include "baselines/FclReference.h"
#include "registry/PlannerRegistry.h"
#include "core/AssemblyFolder.h"
#include "core/MeshIO.h"
#include "core/PathCheck.h"
#include "core/Problem.h"

using namespace unbolt;
namespace fs = std::filesystem;
namespace ob = ompl::base;

namespace {

ob::PlannerPtr planner(const std::string& name, const ExtractionProblem& p) {
    ob::PlannerPtr pl = plannerRegistry().create(name, PlannerContext{p.si, p.scale, &p});
    pl->setProblemDefinition(p.pdef);
    pl->setup();
    return pl;
}

std::vector<Pose> solutionPoses(const ExtractionProblem& p) {
    return posesOf(p, p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates());
}

/// A 0.05 mm sheet (10 x 10) in a closed box (16 x 16 x 6 inside) of 0.1 mm walls: every way out crosses a
/// wall. FCL's check at states 1 % of the space's extent apart (about 0.4 mm here) sees the sheet crossing the lid
/// or the floor only where the two overlap in height (0.15 mm of every step).
fs::path writeThinBox(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("unbolt-fcl-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    writeObj({boxMesh({-5, -5, -0.025}, {5, 5, 0.025})}, dir / "0.obj");
    const double a = 8.0, h = 3.0, t = 0.1;
    writeObj({boxMesh({-a - t, -a - t, -h - t}, {a + t, a + t, -h}), boxMesh({-a - t, -a - t, h}, {a + t, a + t, h + t}),
              boxMesh({-a - t, -a - t, -h}, {-a, a + t, h}), boxMesh({a, -a - t, -h}, {a + t, a + t, h}),
              boxMesh({-a, -a - t, -h}, {a, -a, h}), boxMesh({-a, a, -h}, {a, a + t, h})},
             dir / "1.obj");
    std::ofstream(dir / "scenario.json") << R"({"units": "mm", "penetration_tolerance": 0.005})";
    return dir;
}

}  // namespace

TEST(FclReference, BothAreRegisteredAndSolveAnEasyBuiltInOnTheTriangles) {
    const assets::Scenario s = assets::makeScenario("t-bolt", 1.0);
    for (const std::string name : {"bkpiece-fcl", "rrtconnect-fcl"}) {
        ompl::RNG::setSeed(21);
        const ExtractionProblem p = makeProblem(s.scene);
        const auto checks0 = p.checker->queryCount();
        ob::PlannerPtr pl = planner(name, p);
        ASSERT_EQ(pl->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION) << name;
        const auto* fcl = dynamic_cast<const baselines::FclReferencePlanner*>(pl.get());
        ASSERT_NE(fcl, nullptr) << name;
        EXPECT_GT(fcl->stateChecks(), 0u);
        EXPECT_EQ(p.checker->queryCount() - checks0, fcl->stateChecks()) << "FCL checks count as the problem's";
        const std::vector<Pose> path = solutionPoses(p);
        const PathCheckResult triangles = checkPathOnTriangles(p, path);
        EXPECT_TRUE(triangles.valid) << name << ": segment " << triangles.firstInvalidSegment;
        EXPECT_TRUE(triangles.endsInGoal) << name;
        // The planner checked with FCL at OMPL's default resolution, not with the problem's own.
        EXPECT_DOUBLE_EQ(fcl->fclSpaceInformation()->getStateValidityCheckingResolution(), 0.01);
        EXPECT_NE(p.si->getStateValidityCheckingResolution(), 0.01);
    }
}

TEST(FclReference, StepsOverAThinWallAndTheVerdictOnTheTrianglesRejectsThePath) {
    const fs::path dir = writeThinBox("library");
    LoadOptions options;
    options.cacheNextToMesh = false;
    const ExtractionProblem p = makeProblem(loadAssembly(dir, options));
    ASSERT_EQ(p.startStatus, StartStatus::Valid);
    ompl::RNG::setSeed(5);
    ob::PlannerPtr pl = planner("rrtconnect-fcl", p);
    ASSERT_EQ(pl->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION) << "the discrete check lets the sheet through";
    const auto* fcl = dynamic_cast<const baselines::FclReferencePlanner*>(pl.get());
    const auto& states = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates();
    for (const auto* st : states) EXPECT_TRUE(fcl->fclSpaceInformation()->isValid(st));
    const std::vector<Pose> path = solutionPoses(p);
    EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(states.back()));
    EXPECT_FALSE(checkPathOnTriangles(p, path).valid) << "the box is closed: any way out crosses a wall";
    EXPECT_FALSE(checkPath(p, path).valid);
    fs::remove_all(dir);
}

TEST(FclReference, PlanReportsAPathThatFailsTheVerdictAsNotSolved) {
    const fs::path dir = writeThinBox("cli"), out = dir / "run";
    const std::string cmd = std::string(UNBOLT_BINARY_DIR) + "/tools/unbolt plan --assembly " + dir.string() +
                            " --planner rrtconnect-fcl --time-limit 30 --seed 5 --out " + out.string() + " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    std::array<char, 4096> buf{};
    std::string output;
    while (pipe && std::fgets(buf.data(), buf.size(), pipe)) output += buf.data();
    const int status = pipe ? ::pclose(pipe) : -1;
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 1) << output;
    std::ifstream in(out / "result.json");
    const auto result = nlohmann::json::parse(in);
    EXPECT_FALSE(result.at("solved").get<bool>());
    const std::string why = result.at("status");
    EXPECT_TRUE(why == "path-failed-revalidation" || why == "path-failed-triangle-check") << why;
    EXPECT_GT(result.at("collision_checks").get<long>(), 0);
    fs::remove_all(dir);
}
