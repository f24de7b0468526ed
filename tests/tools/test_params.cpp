// plan --param NAME=VALUE: any registered planner's OMPL parameters, strictly checked, recorded in result.json.
// Runs end on --max-checks, so each is short and the same on any machine.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "tests/tools/CliTestUtil.h"

namespace unbolt {
namespace {

using nlohmann::json;
using test::readText;
using test::runUnbolt;
namespace fs = std::filesystem;

json plan(const std::string& args, const fs::path& out) {
    const auto run = runUnbolt("plan --scenario t-bolt --clearance 1 --seed 7 --time-limit 600 --max-checks 100000 " +
                               args + " --out " + out.string());
    EXPECT_TRUE(run.code == 0 || run.code == 1) << run.output;
    return json::parse(readText(out / "result.json"));
}

TEST(PlanParam, ChangesTheTreeAndResultJsonRecordsIt) {
    const fs::path dir = test::tempDir("param-tree");
    // mabrrt solves this T-bolt by its probes before any iteration; without them the bandit must grow a tree.
    const json plain = plan("--planner mabrrt", dir / "plain");
    const json noProbes = plan("--planner mabrrt --param axis_probes=0", dir / "no-probes");
    EXPECT_EQ(plain.at("params"), json::object());
    EXPECT_EQ(noProbes.at("params"), json({{"axis_probes", "0"}}));
    EXPECT_NE(plain.at("tree").at("fingerprint"), noProbes.at("tree").at("fingerprint"));
    EXPECT_EQ(plain.at("iterations"), 0);
    EXPECT_GT(noProbes.at("iterations").get<long>(), 0);
    // The same parameters reproduce the run; a baseline takes its own (OMPL RRT's steering range).
    EXPECT_EQ(plan("--planner mabrrt --param axis_probes=0", dir / "again").at("tree"), noProbes.at("tree"));
    const json rrt = plan("--planner rrt", dir / "rrt");
    const json shortSteps = plan("--planner rrt --param range=2 --param goal_bias=0.1", dir / "rrt-range");
    EXPECT_EQ(shortSteps.at("params"), json({{"goal_bias", "0.1"}, {"range", "2"}}));
    EXPECT_NE(rrt.at("tree").at("fingerprint"), shortSteps.at("tree").at("fingerprint"));
    fs::remove_all(dir);
}

TEST(PlanParam, UnknownNamesAndRefusedValuesExitTwoSayingWhy) {
    const fs::path out = test::tempDir("param-bad");
    const std::string base = "plan --scenario t-bolt --time-limit 1 --out " + out.string() + " ";
    const auto unknown = runUnbolt(base + "--planner mabrrt --param no_such_thing=1");
    EXPECT_EQ(unknown.code, 2) << unknown.output;
    for (const char* text : {"--param no_such_thing", "has no parameter", "delta", "window", "axis_probes"})
        EXPECT_NE(unknown.output.find(text), std::string::npos) << text << " in " << unknown.output;
    const auto rrtUnknown = runUnbolt(base + "--planner rrt --param delta=1");
    EXPECT_EQ(rrtUnknown.code, 2) << rrtUnknown.output;
    EXPECT_NE(rrtUnknown.output.find("range"), std::string::npos) << rrtUnknown.output;  // rrt's own names
    // Values the parameter's type cannot hold, or would hold as another value, say so; a parameter that declares
    // a range suggestion (a bool's 0,1) names it.
    for (const char* bad : {"window=2.5", "window=-1", "delta=1x", "axis_probes=2", "range=1e400"}) {
        const auto run = runUnbolt(base + "--planner mabrrt --param " + bad);
        EXPECT_EQ(run.code, 2) << bad << ": " << run.output;
        EXPECT_NE(run.output.find(std::string("--param ") + bad), std::string::npos) << run.output;
        EXPECT_NE(run.output.find("cannot take"), std::string::npos) << bad << ": " << run.output;
    }
    const auto boolean = runUnbolt(base + "--planner mabrrt --param axis_probes=2");
    EXPECT_NE(boolean.output.find("its values are 0,1"), std::string::npos) << boolean.output;
    // A value of the right type that the planner's setup refuses.
    const auto zero = runUnbolt(base + "--planner mabrrt --param window=0");
    EXPECT_EQ(zero.code, 2) << zero.output;
    EXPECT_NE(zero.output.find("window"), std::string::npos) << zero.output;
    for (const char* malformed : {"--param delta", "--param =1", "--param delta=1 --param delta=2"}) {
        const auto run = runUnbolt(base + malformed);
        EXPECT_EQ(run.code, 2) << malformed << ": " << run.output;
        EXPECT_NE(run.output.find("--param"), std::string::npos) << run.output;
    }
    EXPECT_FALSE(fs::exists(out / "result.json"));
    fs::remove_all(out);
}

TEST(BenchParam, EveryRunPlansWithItAndTheLogsAndResumeAgree) {
    const fs::path dir = test::tempDir("param-bench");
    const std::string grid = "bench --scenarios t-bolt --planners mabrrt,rrt --runs 1 --time-limit 600 "
                             "--max-checks 20000 ";
    const auto run = runUnbolt(grid + "--param range=2 --out " + (dir / "b").string());
    ASSERT_EQ(run.code, 0) << run.output;
    for (const char* planner : {"mabrrt", "rrt"}) {
        const json result = json::parse(readText(dir / "b" / "runs" / "t-bolt" / planner / "0" / "result.json"));
        EXPECT_EQ(result.at("params"), json({{"range", "2"}})) << planner;
    }
    EXPECT_EQ(json::parse(readText(dir / "b" / "bench.json")).at("params"), json({{"range", "2"}}));
    // The OMPL log's planner settings are the values the runs planned with (once per planner).
    const std::string log = readText(dir / "b" / "t-bolt.log");
    std::size_t at = 0, found = 0;
    while ((at = log.find("\nrange = 2\n", at)) != std::string::npos) ++found, ++at;
    EXPECT_EQ(found, 2u) << log;
    // Resuming with other parameters would mix two settings in one grid: refused, naming the option.
    const auto mixed = runUnbolt(grid + "--out " + (dir / "b").string());
    EXPECT_EQ(mixed.code, 2) << mixed.output;
    EXPECT_NE(mixed.output.find("--param"), std::string::npos) << mixed.output;
    // A parameter one planner of the list does not declare stops the bench before any run.
    const auto lacking = runUnbolt(grid + "--param delta=2 --out " + (dir / "c").string());
    EXPECT_EQ(lacking.code, 2) << lacking.output;
    EXPECT_NE(lacking.output.find("planner rrt has no parameter \"delta\""), std::string::npos) << lacking.output;
    EXPECT_FALSE(fs::exists(dir / "c" / "runs.csv"));
    // Slurm shards run the same grid: the array task's command carries the parameter.
    const auto slurm = runUnbolt(grid + "--param range=2 --slurm --dry-run --out " + (dir / "s").string());
    ASSERT_EQ(slurm.code, 0) << slurm.output;
    EXPECT_NE(readText(dir / "s" / "slurm" / "shard.sbatch").find("--param 'range=2'"), std::string::npos)
        << readText(dir / "s" / "slurm" / "shard.sbatch");
    fs::remove_all(dir);
}

}  // namespace
}  // namespace unbolt
