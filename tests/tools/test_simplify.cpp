// Issue 17 end to end: `unbolt plan` simplifies every solution by default, keeps it only if it passes the
// final check, reports path quality (lengths, states, time, minimum clearance) and exports a trajectory.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

#include "assets/Scenarios.h"
#include "core/PathCheck.h"
#include "core/Problem.h"
#include "tests/tools/CliTestUtil.h"

namespace unbolt {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using test::runUnbolt;

std::vector<Pose> posesOfJson(const json& path) {
    std::vector<Pose> poses;
    for (const auto& s : path) {
        Pose p;
        p.translation = {s[0].get<double>(), s[1].get<double>(), s[2].get<double>()};
        poses.push_back(p);
    }
    return poses;
}

double lengthOf(const std::vector<Pose>& path) {
    double l = 0;
    for (std::size_t i = 1; i < path.size(); ++i) l += (path[i].translation - path[i - 1].translation).norm();
    return l;
}

class EveryScenario : public ::testing::TestWithParam<std::string> {};

// MAB-RRT with a fixed seed and a collision-check budget (reproducible under any load), at half the
// scenario's largest clearance (the same passages, solved in a few seconds); the run's simplified path
// must be kept, no longer than the raw one, and pass an independent re-check.
TEST_P(EveryScenario, SimplifiedPathIsNoLongerAndPassesTheFinalCheck) {
    const std::string name = GetParam();
    double clearance = 0;
    for (const auto& s : assets::builtinScenarios())
        if (s.name == name) clearance = 0.5 * s.maxClearance;
    const fs::path out = test::tempDir("simplify-" + name);
    const auto run = runUnbolt("plan --scenario " + name + " --clearance " + std::to_string(clearance) +
                               " --planner mabrrt --seed 3 --time-limit 600 --max-checks 2000000 --out " + out.string());
    ASSERT_EQ(run.code, 0) << run.output;
    const json j = json::parse(test::readText(out / "result.json"));
    ASSERT_TRUE(j.at("solved").get<bool>());
    const json& s = j.at("simplification");
    EXPECT_EQ(s.at("kept"), "simplified") << s.dump();
    EXPECT_LE(j.at("path_length").get<double>(), j.at("raw_path_length").get<double>());
    // Not fewer states: OMPL's shortcutPath joins points inside two segments, so a shorter path can have a state
    // more per shortcut (snap-fit at 0.5 mm, mabrrt's 4-state probe path: 63.2 -> 51.8 mm in 5 states).
    EXPECT_LE(j.at("path_states").get<std::size_t>(), 2 * j.at("raw_path_states").get<std::size_t>());
    EXPECT_TRUE(j.at("path_check").at("valid").get<bool>());
    EXPECT_TRUE(j.at("path_check").at("ends_in_goal").get<bool>());
    EXPECT_GE(s.at("time_s").get<double>(), 0.0);
    EXPECT_NE(run.output.find("simplified   raw"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("clearance    "), std::string::npos) << run.output;

    // Independently: the written path, re-checked on a fresh problem, starts assembled and ends in the goal.
    const auto scenario = assets::makeScenario(name, clearance);
    const ExtractionProblem problem = makeProblem(scenario.scene);
    const std::vector<Pose> path = posesOfJson(j.at("path"));
    ASSERT_GE(path.size(), 2u);
    EXPECT_TRUE(path.front().translation.isZero());
    const PathCheckResult check = checkPath(problem, path);
    EXPECT_TRUE(check.valid) << "segment " << check.firstInvalidSegment << " depth " << check.maxDepth;
    EXPECT_TRUE(check.endsInGoal);
    EXPECT_NEAR(lengthOf(path), j.at("path_length").get<double>(), 1e-9 * (1 + lengthOf(path)));

    // The minimum clearance is where it says: the distance at the reported pose, never a penetration
    // beyond the tolerance, and no larger than the distance at the path's start.
    const json& c = j.at("min_clearance");
    Pose at;
    at.translation = {c.at("pose")[0].get<double>(), c.at("pose")[1].get<double>(), c.at("pose")[2].get<double>()};
    const double d = c.at("distance").get<double>();
    EXPECT_NEAR(problem.checker->signedDistance(at, problem.scale), d, 1e-9 * problem.scale);
    EXPECT_GE(d, -problem.tolerance);
    EXPECT_LE(d, problem.checker->signedDistance(path.front(), problem.scale) + 1e-12);
    fs::remove_all(out);
}

/// The translation scenarios (the rotation ones are planned in SE(3); their MAB-RRT is another branch's work).
std::vector<std::string> scenarioNames() {
    std::vector<std::string> names;
    for (const auto& s : assets::builtinScenarios())
        if (!s.rotationRequired) names.push_back(s.name);
    return names;
}

INSTANTIATE_TEST_SUITE_P(Builtin, EveryScenario, ::testing::ValuesIn(scenarioNames()),
                         [](const auto& info) { return test::paramName(info.param); });

TEST(PlanSimplify, NoSimplifyKeepsTheRawPathAndTrajectoryFollowsTheFinalPath) {
    const fs::path out = test::tempDir("simplify-raw");
    const std::string common = "plan --scenario socket --planner mabrrt --seed 3 --time-limit 600 --max-checks 2000000 ";
    const auto raw = runUnbolt(common + "--no-simplify --out " + (out / "raw").string());
    ASSERT_EQ(raw.code, 0) << raw.output;
    const json r = json::parse(test::readText(out / "raw" / "result.json"));
    EXPECT_EQ(r.at("simplification").at("kept"), "raw");
    EXPECT_EQ(r.at("path_states"), r.at("raw_path_states"));
    EXPECT_EQ(r.at("path_length"), r.at("raw_path_length"));

    const fs::path csv = out / "trajectory.csv";
    const auto simp = runUnbolt(common + "--export-trajectory " + csv.string() +
                                " --speed 4 --trajectory-step 0.5 --out " + (out / "simp").string());
    ASSERT_EQ(simp.code, 0) << simp.output;
    const json s = json::parse(test::readText(out / "simp" / "result.json"));
    EXPECT_EQ(s.at("raw_path_length"), r.at("path_length")) << "same seed, same raw path";
    std::istringstream in(test::readText(csv));
    std::string line, last;
    std::getline(in, line);
    EXPECT_EQ(line, "t,x,y,z,vx,vy,vz");
    std::size_t rows = 0;
    while (std::getline(in, line)) {
        ++rows;
        last = line;
    }
    const double length = s.at("path_length").get<double>();
    EXPECT_GE(rows, static_cast<std::size_t>(length / 0.5));
    EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), length / 4.0, 1e-6 * length);  // translation only: t = L / V
    fs::remove_all(out);
}

TEST(PlanSimplify, BadOptionsExitTwoNamingThem) {
    const std::string base = "plan --scenario socket --out " + test::tempDir("simplify-bad").string() + " ";
    for (const auto& [args, named] : std::vector<std::pair<std::string, std::string>>{
             {"--no-simplify --simplify-time 1", "--simplify-time"},
             {"--no-simplify --smooth", "--smooth"},
             {"--speed 3", "--speed"},
             {"--trajectory-step 1", "--trajectory-step"},
             {"--export-trajectory /tmp/t.csv --speed 0", "--speed"},
             {"--simplify-time -1", "--simplify-time"}}) {
        const auto run = runUnbolt(base + args);
        EXPECT_EQ(run.code, 2) << args << "\n" << run.output;
        EXPECT_NE(run.output.find(named), std::string::npos) << args << "\n" << run.output;
    }
}

}  // namespace
}  // namespace unbolt
