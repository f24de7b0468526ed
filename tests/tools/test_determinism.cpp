// Issue 8: the same seed gives the same tree and path, on repeated runs and across `bench --jobs` values,
// for every registered planner. Each run is its own `unbolt` process (OMPL's seed can be set once per
// process). Runs end on --max-checks, never on the clock, so the result does not depend on machine load.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "registry/PlannerRegistry.h"
#include "tests/tools/CliTestUtil.h"

namespace unbolt {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::readText;
using test::runUnbolt;

// The T-bolt at 1 mm clearance: a 50 mm channel that no single motion crosses, so every sampling planner
// grows a tree of several vertices within its budget (checked below), in about a second per run.
constexpr const char* kScene = "--scenario t-bolt --clearance 1";
/// Budget per run: collision checks, or simulation steps for the physics planners (about 20k steps/s).
long budgetOf(const std::string& planner) { return planner == "bk-rrt" || planner == "bfs" ? 20000 : 100000; }

json planOnce(const std::string& planner, long seed, const fs::path& out) {
    const auto run = runUnbolt("plan " + std::string(kScene) + " --planner " + planner + " --seed " +
                               std::to_string(seed) + " --time-limit 600 --max-checks " +
                               std::to_string(budgetOf(planner)) + " --out " + out.string());
    EXPECT_TRUE(run.code == 0 || run.code == 1) << run.output;
    return json::parse(readText(out / "result.json"));
}

/// What must be equal between two runs of one seed: the tree, the path and the counts that describe them.
void expectSameRun(const json& a, const json& b, const std::string& what) {
    for (const char* key : {"solved", "status", "iterations", "collision_checks", "path", "tree"})
        EXPECT_EQ(a.at(key), b.at(key)) << what << ": \"" << key << "\" differs";
}

class SameSeed : public ::testing::TestWithParam<std::string> {};

TEST_P(SameSeed, RepeatedRunsGrowTheSameTreeAndPath) {
    const std::string planner = GetParam();
    const fs::path dir = test::tempDir("determinism-" + planner);
    const json first = planOnce(planner, 7, dir / "a");
    const json second = planOnce(planner, 7, dir / "b");
    // The budget, not the clock, ended every unsolved run.
    if (!first.at("solved").get<bool>()) {
        const auto work = first.contains("simulation_steps") ? first.at("simulation_steps") : first.at("collision_checks");
        EXPECT_GE(work.get<long>(), budgetOf(planner)) << planner << " stopped before its budget: " << first.at("status");
    }
    expectSameRun(first, second, planner);
    // A different seed is a different run, or equal fingerprints would prove nothing. Exempt: runs that
    // involve no randomness (breadth-first search; MateVec-TRRT's straight probe, a tree of 2 vertices;
    // mabrrt solved by its probes along the scene's face-normal axes before any iteration).
    const json third = planOnce(planner, 8, dir / "c");
    const bool probesOnly = planner == "mabrrt" && first.at("iterations").get<long>() == 0;
    if (planner != "bfs" && !probesOnly && first.at("tree").at("vertices").get<int>() > 2) {
        EXPECT_NE(first.at("tree").at("fingerprint"), third.at("tree").at("fingerprint")) << planner;
    }
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredPlanner, SameSeed, ::testing::ValuesIn(plannerRegistry().names()),
                         [](const auto& info) { return test::paramName(info.param); });

TEST(SameSeedAcrossJobs, BenchWithOneAndTwoJobsRecordsTheSameRuns) {
    // Every planner, two runs each, under one budget for all: with --jobs 2 two runs share the machine,
    // which must change nothing but the timings.
    const fs::path dir = test::tempDir("determinism-jobs");
    const auto names = plannerRegistry().names();
    std::string planners;
    for (const auto& n : names) planners += (planners.empty() ? "" : ",") + n;
    for (const char* jobs : {"1", "2"}) {
        const auto run = runUnbolt("bench --scenarios t-bolt --planners " + planners +
                                   " --runs 2 --time-limit 600 --max-checks 20000 --jobs " + jobs + " --out " +
                                   (dir / jobs).string());
        ASSERT_TRUE(run.code == 0 || run.code == 1) << run.output;
    }
    int compared = 0;
    for (const auto& planner : names)
        for (const char* run : {"0", "1"}) {
            const fs::path rel = fs::path("runs") / "t-bolt" / planner / run / "result.json";
            ASSERT_TRUE(fs::exists(dir / "1" / rel) && fs::exists(dir / "2" / rel)) << rel;
            const json one = json::parse(readText(dir / "1" / rel));
            const json two = json::parse(readText(dir / "2" / rel));
            EXPECT_EQ(one.at("seed"), two.at("seed")) << rel;
            expectSameRun(one, two, rel.string());
            ++compared;
        }
    EXPECT_EQ(compared, 2 * static_cast<int>(names.size()));
    // Resuming with another budget would mix runs of two settings: refused, naming the option.
    const auto mixed = runUnbolt("bench --scenarios t-bolt --planners " + planners +
                                 " --runs 2 --time-limit 600 --max-checks 30000 --out " + (dir / "1").string());
    EXPECT_EQ(mixed.code, 2) << mixed.output;
    EXPECT_NE(mixed.output.find("--max-checks"), std::string::npos) << mixed.output;
    fs::remove_all(dir);
}

}  // namespace
}  // namespace unbolt
