// OMPL.app problems end to end: export --omplapp, plan/info/replay/render --problem, plan --insert,
// plan --export-omplapp, and one clear exit-2 error per bad problem file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <regex>

#include "assets/Scenarios.h"
#include "tests/tools/CliTestUtil.h"

namespace fs = std::filesystem;
using namespace unbolt::test;

namespace {

nlohmann::json readJson(const fs::path& f) { return nlohmann::json::parse(readText(f)); }

void writeFile(const fs::path& f, const std::string& text) {
    std::ofstream out(f);
    out << text;
}

/// Replaces the line starting with `key =` (the whole line) by `line`; the line must exist.
std::string replaceLine(const std::string& cfg, const std::string& key, const std::string& line) {
    const std::regex re("(^|\n)" + std::regex_replace(key, std::regex(R"([.])"), R"(\.)") + " = [^\n]*");
    EXPECT_TRUE(std::regex_search(cfg, re)) << key;
    return std::regex_replace(cfg, re, "$1" + line, std::regex_constants::format_first_only);
}

/// The largest distance between two result.json paths' states (same length asserted).
double pathDistance(const nlohmann::json& a, const nlohmann::json& b) {
    EXPECT_EQ(a.size(), b.size());
    double worst = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        for (std::size_t k = 0; k < a[i].size(); ++k) worst = std::max(worst, std::abs(a[i][k].get<double>() - b[i][k].get<double>()));
    return worst;
}

}  // namespace

class OmplAppRoundTrip : public ::testing::TestWithParam<std::string> {};

// A built-in written as OMPL.app's .cfg + Collada and planned with --problem plans as the built-in does: the same
// start validity, tolerance and, for one seed, the same path, to the last bit (the loader reads the coordinates
// as the file writes them, not in assimp's single precision).
TEST_P(OmplAppRoundTrip, PlansTheSameAsTheBuiltIn) {
    const std::string name = GetParam();
    const fs::path dir = tempDir("omplapp-rt-" + paramName(name));
    ASSERT_EQ(runUnbolt("export --scenario " + name + " --omplapp " + (dir / "cfg").string()).code, 0);
    const fs::path cfg = dir / "cfg" / (name + ".cfg");
    ASSERT_TRUE(fs::exists(cfg)) << cfg;
    const std::string common = " --planner mabrrt --seed 3 --time-limit 20 --max-checks 200000 --no-simplify";
    const CliRun a = runUnbolt("plan --scenario " + name + common + " --out " + (dir / "a").string());
    const CliRun b = runUnbolt("plan --problem " + cfg.string() + common + " --out " + (dir / "b").string() +
                               " --export-omplapp " + (dir / "b.path").string());
    ASSERT_EQ(a.code, 0) << a.output;
    ASSERT_EQ(b.code, 0) << b.output;
    const auto ra = readJson(dir / "a" / "result.json"), rb = readJson(dir / "b" / "result.json");
    EXPECT_EQ(ra["status"], rb["status"]);
    EXPECT_EQ(ra["state_space"], rb["state_space"]);
    EXPECT_DOUBLE_EQ(ra["penetration_tolerance"].get<double>(), rb["penetration_tolerance"].get<double>());
    EXPECT_EQ(pathDistance(ra["path"], rb["path"]), 0.0) << ra["path"].dump() << "\n" << rb["path"].dump();
    EXPECT_EQ(ra["tree"]["fingerprint"], rb["tree"]["fingerprint"]);
    // The .path has one OMPL.app state per path state, and replay reads it back as the same path.
    std::istringstream lines(readText(dir / "b.path"));
    std::string line;
    std::size_t n = 0;
    while (std::getline(lines, line)) n += line.empty() ? 0 : 1;
    EXPECT_EQ(n, rb["path"].size());
    const CliRun replay = runUnbolt("replay --problem " + cfg.string() + " --path " + (dir / "b.path").string() +
                                    " --out " + (dir / "replay").string());
    EXPECT_EQ(replay.code == 0 || replay.code == 1, true) << replay.output;
    EXPECT_NE(replay.output.find("replaying " + std::to_string(n) + " states"), std::string::npos) << replay.output;
}

INSTANTIATE_TEST_SUITE_P(BuiltIns, OmplAppRoundTrip, ::testing::Values("socket", "key-lock"),
                         [](const auto& info) { return paramName(info.param); });

// Every built-in and its export plan the same tree, vertex for vertex, for one seed and a check budget (so the
// comparison does not depend on the machine's speed): the same scene, to the last bit, in both.
TEST(OmplAppRoundTrip, EveryBuiltInGrowsTheSameTree) {
    const fs::path dir = tempDir("omplapp-rt-all");
    const std::string common = " --planner mabrrt --seed 5 --time-limit 600 --max-checks 1500 --no-simplify";
    std::size_t compared = 0;
    for (const auto& info : unbolt::assets::builtinScenarios()) {
        const std::string name = info.name;
        SCOPED_TRACE(name);
        const fs::path out = dir / paramName(name);
        ASSERT_EQ(runUnbolt("export --scenario " + name + " --omplapp " + (out / "cfg").string()).code, 0);
        const CliRun a = runUnbolt("plan --scenario " + name + common + " --out " + (out / "a").string());
        const CliRun b = runUnbolt("plan --problem " + (out / "cfg" / (name + ".cfg")).string() + common + " --out " +
                                   (out / "b").string());
        EXPECT_EQ(a.code, b.code) << a.output << b.output;
        const auto ra = readJson(out / "a" / "result.json"), rb = readJson(out / "b" / "result.json");
        EXPECT_EQ(ra["status"], rb["status"]);
        EXPECT_EQ(ra["start_depth"], rb["start_depth"]);
        EXPECT_EQ(ra["penetration_tolerance"], rb["penetration_tolerance"]);
        EXPECT_EQ(ra["rotation_center"], rb["rotation_center"]);
        EXPECT_EQ(ra["collision_checks"], rb["collision_checks"]);
        EXPECT_EQ(ra["tree"], rb["tree"]);  // vertices, edges and the fingerprint of every state
        EXPECT_EQ(ra["path"], rb["path"]);
        EXPECT_GT(ra["tree"]["vertices"].get<int>(), 1);
        ++compared;
    }
    EXPECT_GE(compared, 16u);
}

// plan --insert: from the end of the reference path into the assembled pose, the path ending on it.
TEST(OmplAppCli, InsertEndsOnTheAssembledPose) {
    const fs::path dir = tempDir("omplapp-insert");
    const CliRun r = runUnbolt("plan --scenario socket --insert --replay --seed 2 --time-limit 20 --max-checks 200000 --out " +
                               dir.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const auto j = readJson(dir / "result.json");
    // The replay's goal is the pose too: the part tracked into the assembled pose counts as having reached it.
    EXPECT_TRUE(j["replay"]["separated"].get<bool>()) << j["replay"].dump();
    EXPECT_TRUE(j["replay"]["physical"].get<bool>()) << j["replay"].dump();
    EXPECT_TRUE(j["triangle_check"]["valid"].get<bool>());
    EXPECT_TRUE(j["triangle_check"]["ends_in_goal"].get<bool>());
    const auto& path = j["path"];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(path.back()[k].get<double>(), 0.0) << path.dump();
    EXPECT_GT(std::abs(path.front()[2].get<double>()), 1.0) << path.dump();  // started outside the socket
    EXPECT_EQ(runUnbolt("plan --assembly /nonexistent --insert --out " + dir.string()).code, 2);
    const CliRun noScenario = runUnbolt("plan --scenario socket --insert --insert-direction sideways --out " + dir.string());
    EXPECT_EQ(noScenario.code, 2) << noScenario.output;
}

// Every bad problem file: exit 2, one message naming the file, the key and what to do.
TEST(OmplAppCli, BadProblemFilesNameTheFileAndTheKey) {
    const fs::path dir = tempDir("omplapp-bad");
    ASSERT_EQ(runUnbolt("export --scenario socket --omplapp " + dir.string()).code, 0);
    const std::string good = readText(dir / "socket.cfg");
    ASSERT_EQ(runUnbolt("info --problem " + (dir / "socket.cfg").string()).code, 0);
    struct Case {
        std::string name, text, key, what;
    };
    const std::vector<Case> cases = {
        {"no-robot", replaceLine(good, "robot", ""), "[problem] robot", "missing"},
        {"robot-file", replaceLine(good, "robot", "robot = nowhere.dae"), "[problem] robot", "does not exist"},
        {"no-theta", replaceLine(good, "start.theta", ""), "[problem] start.theta", "missing"},
        {"not-a-number", replaceLine(good, "goal.x", "goal.x = ten"), "[problem] goal.x", "not a finite number"},
        {"section", good + "\n[solver]\nx = 1\n", "[solver]", "unknown section"},
        {"unknown-key", replaceLine(good, "start.x", "start.xx = 0"), "start.xx", "unknown key"},
        {"twice", good + "\n[problem]\nworld = again.dae\n", "[problem] world", "given twice"},
        {"outside", replaceLine(good, "start.z", "start.z = 1e6"), "[problem] start.z", "outside the volume"},
        {"volume", replaceLine(good, "volume.max.z", ""), "[problem] volume.max.z", "missing"},
        {"axis", replaceLine(replaceLine(good, "start.axis.x", "start.axis.x = 0"), "start.theta", "start.theta = 1"),
         "[problem] start.axis.x", "length 0"},
        {"runs", replaceLine(good, "run_count", "run_count = 0"), "[benchmark] run_count", "whole number"},
        {"goal-kind", replaceLine(good, "goal", "goal = sideways"), "[unbolt] goal", "neither disassembled nor pose"},
        {"before-section", "robot = r.dae\n" + good, "robot", "before any section"},
        {"start-collides", replaceLine(good, "start.z", "start.z = 8"), "[problem] start.x/y/z", "penetrates"},
        {"goal-collides",
         replaceLine(replaceLine(good, "goal", "goal = pose"), "goal.z", "goal.z = 8"), "[problem] goal",
         "penetrates"},
        // OMPL.app's 2-D problems (as its resources/2D/*.cfg write them) and its control problems.
        {"planar",
         "[problem]\nname = Maze\nrobot = socket_robot.dae\nworld = socket_env.dae\nstart.x = 0.01\nstart.y = -0.15\n"
         "start.theta = 0.0\ngoal.x = 41.01\ngoal.y = -0.15\ngoal.theta = 0.8\nvolume.min.x = -55.0\n"
         "volume.min.y = -55.0\nvolume.max.x = 55.0\nvolume.max.y = 55.0\n[planner]\nrrt=\n",
         "[problem] start.z", "2-D problem"},
        {"control", replaceLine(good, "robot", "robot = socket_robot.dae\ncontrol = kinematic_car"),
         "[problem] control", "control-based"},
    };
    for (const auto& c : cases) {
        const fs::path file = dir / (c.name + ".cfg");
        writeFile(file, c.text);
        const CliRun r = runUnbolt("info --problem " + file.string());
        EXPECT_EQ(r.code, 2) << c.name << ": " << r.output;
        EXPECT_NE(r.output.find(file.string()), std::string::npos) << c.name << ": " << r.output;
        EXPECT_NE(r.output.find(c.key), std::string::npos) << c.name << ": " << r.output;
        EXPECT_NE(r.output.find(c.what), std::string::npos) << c.name << ": " << r.output;
        EXPECT_NE(r.output.find(';'), std::string::npos) << c.name << " says what to do: " << r.output;
    }
}

// [planner] options are the planner's parameters when it plans (the first instance of it), under --param; an option
// the planner does not declare names the line and the key.
TEST(OmplAppCli, PlannerOptionsAreThePlannersParameters) {
    const fs::path dir = tempDir("omplapp-options");
    ASSERT_EQ(runUnbolt("export --scenario socket --omplapp " + dir.string()).code, 0);
    const std::string good = readText(dir / "socket.cfg");
    const std::string common = " --planner rrtconnect --seed 4 --max-checks 3000 --no-simplify";
    const auto plan = [&](const std::string& text, const std::string& extra, const std::string& out) {
        writeFile(dir / (out + ".cfg"), text);
        return runUnbolt("plan --problem " + (dir / (out + ".cfg")).string() + common + extra + " --out " +
                         (dir / out).string());
    };
    const auto withOption = [&](const std::string& option) {  // after the exported "rrtconnect =" instance
        const std::string instance = "\nrrtconnect =\n";
        std::string text = good;
        EXPECT_NE(text.find(instance), std::string::npos) << text;
        return text.replace(text.find(instance), instance.size(), instance + option + "\n");
    };
    ASSERT_EQ(plan(good, "", "plain").code, 1);  // the budget stops it: the trees are compared
    const std::string ranged = withOption("rrtconnect.range = 0.5");
    ASSERT_EQ(plan(ranged, "", "ranged").code, 1);
    const auto plain = readJson(dir / "plain" / "result.json"), withRange = readJson(dir / "ranged" / "result.json");
    EXPECT_EQ(withRange["params"]["range"], "0.5");
    EXPECT_TRUE(plain["params"].empty());
    EXPECT_NE(withRange["tree"]["fingerprint"], plain["tree"]["fingerprint"]);  // applied, not only recorded
    // The command line wins; kpiece's option does not reach rrtconnect.
    const CliRun over = plan(withOption("rrtconnect.range = 0.5\nkpiece.range = 7"), " --param range=2", "over");
    EXPECT_NE(over.output.find("command line wins"), std::string::npos) << over.output;
    EXPECT_EQ(readJson(dir / "over" / "result.json")["params"]["range"], "2");
    const CliRun typo = plan(withOption("rrtconnect.rnage = 0.5"), "", "typo");
    EXPECT_EQ(typo.code, 2) << typo.output;
    EXPECT_NE(typo.output.find("typo.cfg:"), std::string::npos) << typo.output;
    EXPECT_NE(typo.output.find("[planner] rrtconnect.rnage"), std::string::npos) << typo.output;
    EXPECT_NE(typo.output.find("range"), std::string::npos) << typo.output;  // the planner's parameters
    const CliRun value = plan(withOption("rrtconnect.intermediate_states = x"), "", "value");
    EXPECT_EQ(value.code, 2) << value.output;
    EXPECT_NE(value.output.find("[planner] rrtconnect.intermediate_states"), std::string::npos) << value.output;
}

// bench --problems DIR: each .cfg a scenario under its [problem] name, with its own time limit and run count.
TEST(OmplAppCli, BenchTakesEachProblemsTimeLimitAndRunCount) {
    const fs::path dir = tempDir("omplapp-bench");
    ASSERT_EQ(runUnbolt("export --scenario socket --omplapp " + (dir / "problems").string() + " --time-limit 7 --runs 2")
                  .code,
              0);
    ASSERT_EQ(
        runUnbolt("export --scenario slide-lift --omplapp " + (dir / "problems").string() + " --time-limit 9 --runs 3")
            .code,
        0);
    const CliRun r = runUnbolt("bench --problems " + (dir / "problems").string() + " --planners mabrrt --out " +
                               (dir / "out").string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::map<std::string, int> rows;
    for (const auto& line : dataLines(dir / "out" / "runs.csv")) ++rows[line.substr(0, line.find(','))];
    EXPECT_EQ(rows["socket"], 2);
    EXPECT_EQ(rows["slide-lift"], 3);
    const std::string log = readText(dir / "out" / "slide-lift.log");
    EXPECT_NE(log.find("Experiment slide-lift"), std::string::npos);
    EXPECT_NE(log.find("\n9 seconds per run"), std::string::npos) << log.substr(0, 400);
    EXPECT_NE(log.find("\n3 runs per planner"), std::string::npos);
    EXPECT_NE(readText(dir / "out" / "socket.log").find("\n7 seconds per run"), std::string::npos);
    // Given on the command line, --runs applies to every problem.
    const CliRun one = runUnbolt("bench --problems " + (dir / "problems").string() + " --planners mabrrt --runs 1 --out " +
                                 (dir / "out1").string());
    ASSERT_EQ(one.code, 0) << one.output;
    EXPECT_EQ(dataLines(dir / "out1" / "runs.csv").size(), 2u);
}

// bench --problems DIR --slurm: the array task's and the merge job's commands read the same .cfg files, so each
// problem keeps its own time limit and run count there too (no --runs or --time-limit in the scripts).
TEST(OmplAppCli, BenchSlurmKeepsEachProblemsTimeLimitAndRunCount) {
    const fs::path dir = tempDir("omplapp-bench-slurm"), problems = dir / "problems", out = dir / "out";
    ASSERT_EQ(runUnbolt("export --scenario socket --omplapp " + problems.string() + " --time-limit 7 --runs 2").code, 0);
    ASSERT_EQ(runUnbolt("export --scenario slide-lift --omplapp " + problems.string() + " --time-limit 9 --runs 3").code,
              0);
    const std::string grid = "--problems " + problems.string() + " --planners mabrrt --max-checks 3000";
    const CliRun dry = runUnbolt("bench " + grid + " --out " + out.string() + " --slurm --shards 1 --dry-run");
    ASSERT_EQ(dry.code, 0) << dry.output;
    for (const char* script : {"shard.sbatch", "merge.sbatch"}) {
        const std::string text = readText(out / "slurm" / script);
        EXPECT_NE(text.find("--problems '" + fs::absolute(problems).string() + "'"), std::string::npos) << text;
        EXPECT_EQ(text.find("--runs"), std::string::npos) << text;
        EXPECT_EQ(text.find("--time-limit"), std::string::npos) << text;
    }
    // The array task's command, run here, then the merge job's.
    const CliRun task = runUnbolt("bench " + grid + " --jobs 1 --shard 1/1 --out " + (out / "shards" / "1").string());
    ASSERT_EQ(task.code, 0) << task.output;
    const CliRun merge = runUnbolt("bench " + grid + " --out " + out.string() + " --slurm --shards 1 --merge");
    ASSERT_EQ(merge.code, 0) << merge.output;
    std::map<std::string, int> rows;
    for (const auto& line : dataLines(out / "runs.csv")) ++rows[line.substr(0, line.find(','))];
    EXPECT_EQ(rows["socket"], 2);
    EXPECT_EQ(rows["slide-lift"], 3);
    const std::string log = readText(out / "slide-lift.log");
    EXPECT_NE(log.find("\n9 seconds per run"), std::string::npos) << log.substr(0, 400);
    EXPECT_NE(log.find("\n3 runs per planner"), std::string::npos) << log.substr(0, 400);
    EXPECT_NE(readText(out / "socket.log").find("\n7 seconds per run"), std::string::npos);
    // Given on the command line, --runs goes into the scripts and applies to every problem.
    const CliRun given = runUnbolt("bench " + grid + " --runs 1 --out " + (dir / "given").string() +
                                   " --slurm --shards 1 --dry-run");
    ASSERT_EQ(given.code, 0) << given.output;
    EXPECT_NE(readText(dir / "given" / "slurm" / "shard.sbatch").find("--runs 1 "), std::string::npos);
}
