// End-to-end tests of the `unbolt` binary: exit codes, messages and outputs.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "assets/Scenarios.h"
#include "core/PathCheck.h"
#include "core/Problem.h"

namespace fs = std::filesystem;

namespace {
struct CliRun {
    int code = -1;
    std::string output;  // stdout + stderr
};

CliRun runUnbolt(const std::string& args) {
    const std::string cmd = std::string(UNBOLT_BINARY_DIR) + "/tools/unbolt " + args + " 2>&1";
    CliRun r;
    FILE* pipe = ::popen(cmd.c_str(), "r");
    std::array<char, 4096> buf{};
    while (pipe && std::fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
    const int status = pipe ? ::pclose(pipe) : -1;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

fs::path tmp(const std::string& name) {
    fs::path d = fs::temp_directory_path() / ("unbolt-cli-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}

nlohmann::json readJson(const fs::path& f) {
    std::ifstream in(f);
    return nlohmann::json::parse(in);
}
}  // namespace

TEST(Cli, EveryCommandHasHelp) {
    for (const char* cmd : {"scenarios", "info", "plan", "export"}) {
        const CliRun r = runUnbolt(std::string(cmd) + " --help");
        EXPECT_EQ(r.code, 0) << cmd;
        EXPECT_NE(r.output.find("usage: unbolt"), std::string::npos) << cmd;
    }
    EXPECT_EQ(runUnbolt("--help").code, 0);
    EXPECT_EQ(runUnbolt("").code, 2);
}

// The root project(unbolt VERSION ...), passed by CMake: what --version, the package and result.json show.
TEST(Cli, VersionIsTheProjectVersion) {
    const CliRun r = runUnbolt("--version");
    EXPECT_EQ(r.code, 0);
    EXPECT_EQ(r.output, std::string("unbolt ") + UNBOLT_PROJECT_VERSION + "\n");
}

TEST(Cli, ScenariosListsEveryBuiltIn) {
    const CliRun r = runUnbolt("scenarios");
    ASSERT_EQ(r.code, 0);
    for (const auto& s : unbolt::assets::builtinScenarios()) EXPECT_NE(r.output.find(s.name), std::string::npos);
}

TEST(Cli, ScenariosJsonGivesEveryBuiltInWithItsRotationFlag) {
    const CliRun r = runUnbolt("scenarios --json");
    ASSERT_EQ(r.code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    const auto& list = unbolt::assets::builtinScenarios();
    ASSERT_EQ(j.size(), list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
        EXPECT_EQ(j[i].at("name"), list[i].name);
        EXPECT_EQ(j[i].at("clearance").get<double>(), list[i].defaultClearance);
        EXPECT_EQ(j[i].at("max_clearance").get<double>(), list[i].maxClearance);
        EXPECT_EQ(j[i].at("rotation_required").get<bool>(), list[i].rotationRequired);
        EXPECT_EQ(j[i].at("description"), list[i].summary);
    }
    std::size_t rotating = 0;
    for (const auto& s : j) rotating += s.at("rotation_required").get<bool>() ? 1 : 0;
    EXPECT_EQ(rotating, 4u);
}

TEST(Cli, PlanUsesSe3ForARotationScenarioAndOnRequest) {
    // key-lock needs rotation: SE(3) without --rotation; t-bolt stays in R^3 unless asked.
    const fs::path a = tmp("plan-se3-a"), b = tmp("plan-se3-b"), c = tmp("plan-se3-c");
    const std::string common = " --planner rrtconnect --time-limit 30 --max-checks 200 --seed 1 --out ";
    runUnbolt("plan --scenario key-lock" + common + a.string());
    runUnbolt("plan --scenario t-bolt" + common + b.string());
    runUnbolt("plan --scenario t-bolt --rotation" + common + c.string());
    EXPECT_EQ(readJson(a / "result.json").at("state_space"), "SE3");
    const auto centre = readJson(a / "result.json").at("rotation_center");  // what path.csv's turns are about
    const Eigen::Vector3d expected = unbolt::assets::makeScenario("key-lock").scene->rotationCenter();
    ASSERT_EQ(centre.size(), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(centre[static_cast<std::size_t>(i)].get<double>(), expected[i], 1e-12);
    EXPECT_EQ(readJson(b / "result.json").at("state_space"), "R3");
    EXPECT_EQ(readJson(c / "result.json").at("state_space"), "SE3");
}

TEST(Cli, MabRrtTurnsTheKeyAndTheBracketOut) {
    // mabrrt's probes along the scene's face-normal axes, turn probes from the start and their stops: both
    // scenes are solved within a check budget (reproducible on any machine), the path turns the part more
    // than 5 degrees, and it passed the final checks on the pieces and the triangles.
    for (const char* name : {"key-lock", "l-bracket"}) {
        SCOPED_TRACE(name);
        const fs::path out = tmp(std::string("plan-turn-") + name);
        const auto run = runUnbolt(std::string("plan --scenario ") + name +
                                   " --planner mabrrt --seed 1 --time-limit 600 --max-checks 100000 --out " + out.string());
        ASSERT_EQ(run.code, 0) << run.output;
        const auto j = readJson(out / "result.json");
        EXPECT_TRUE(j.at("solved").get<bool>()) << j.at("status");
        EXPECT_TRUE(j.at("triangle_check").at("valid").get<bool>());
        double maxTurn = 0.0;
        for (const auto& s : j.at("path")) {
            ASSERT_EQ(s.size(), 7u);
            const double w = std::min(1.0, std::abs(s[6].get<double>()));
            maxTurn = std::max(maxTurn, 2.0 * std::acos(w));
        }
        EXPECT_GT(maxTurn, 5.0 * M_PI / 180.0);
    }
}

TEST(Cli, BadArgumentsExitTwoNamingTheArgument) {
    struct Case {
        std::string args, mention;
    };
    const std::vector<Case> cases = {
        {"info --scenario no-such-thing", "no-such-thing"},
        {"info --scenario socket --clearance -1", "clearance"},
        {"info", "--scenario/--assembly"},
        {"info --scenario socket --bogus 1", "--bogus"},
        {"info --assembly /nonexistent/dir", "/nonexistent/dir"},
        {"info --scenario socket --penetration-tolerance 0", "--penetration-tolerance"},
        {"plan --scenario socket --out /tmp/x --time-limit abc", "--time-limit"},
        {"plan --scenario socket --out /tmp/x --planner nope", "nope"},
        {"plan --scenario socket", "--out"},
        {"export --scenario socket", "--out"},
        {"frobnicate", "frobnicate"},
    };
    for (const auto& c : cases) {
        const CliRun r = runUnbolt(c.args);
        EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.mention), std::string::npos) << c.args << "\n" << r.output;
    }
}

TEST(Cli, InfoChecksTheStartOfEveryBuiltin) {
    for (const auto& s : unbolt::assets::builtinScenarios()) {
        const CliRun r = runUnbolt("info --scenario " + s.name);
        EXPECT_EQ(r.code, 0) << r.output;
        EXPECT_NE(r.output.find("start        valid"), std::string::npos) << r.output;
    }
}

TEST(Cli, ExportThenInfoOnTheFolder) {
    const fs::path out = tmp("export");
    ASSERT_EQ(runUnbolt("export --scenario cross-pin --out " + out.string()).code, 0);
    EXPECT_TRUE(fs::exists(out / "0.obj"));
    EXPECT_TRUE(fs::exists(out / "1.obj"));
    EXPECT_TRUE(fs::exists(out / "scenario.json"));
    const CliRun r = runUnbolt("info --assembly " + out.string());
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.find("(HACD)"), std::string::npos);  // exported pieces load back as they are
}

TEST(Cli, PlanWritesAValidPathAndTheSeedReproducesIt) {
    const fs::path a = tmp("plan-a"), b = tmp("plan-b");
    const std::string common = "plan --scenario cross-pin --planner mabrrt --time-limit 60 --seed 5 --out ";
    const CliRun ra = runUnbolt(common + a.string());
    ASSERT_EQ(ra.code, 0) << ra.output;
    const CliRun rb = runUnbolt(common + b.string());
    ASSERT_EQ(rb.code, 0) << rb.output;
    const auto ja = readJson(a / "result.json"), jb = readJson(b / "result.json");
    EXPECT_TRUE(ja["solved"].get<bool>());
    EXPECT_EQ(ja["planner"], "mabrrt");
    EXPECT_EQ(ja["seed"], 5);
    EXPECT_EQ(ja["version"], UNBOLT_PROJECT_VERSION);
    EXPECT_EQ(ja["path"], jb["path"]);  // same seed, same path
    EXPECT_EQ(ja["iterations"], jb["iterations"]);
    // Independent check of the written path with a fresh problem.
    auto scenario = unbolt::assets::makeScenario("cross-pin");
    unbolt::ExtractionProblem p = unbolt::makeProblem(scenario.scene);
    std::vector<unbolt::Pose> path;
    for (const auto& s : ja["path"]) {
        unbolt::Pose pose;
        pose.translation = {s[0].get<double>(), s[1].get<double>(), s[2].get<double>()};
        path.push_back(pose);
    }
    ASSERT_GE(path.size(), 2u);
    EXPECT_TRUE(path.front().translation.isZero());
    const auto check = unbolt::checkPath(p, path);
    EXPECT_TRUE(check.valid);
    EXPECT_TRUE(check.endsInGoal);
    std::ifstream csv(a / "path.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header, "x,y,z");
}

TEST(Cli, PlanTraceWritesOneRowPerIteration) {
    const fs::path out = tmp("trace");
    const CliRun r = runUnbolt("plan --scenario t-bolt --seed 2 --time-limit 60 --trace --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream csv(out / "trace.csv");
    ASSERT_TRUE(csv.good());
    std::string header, line;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("iteration,arm", 0), 0u) << header;
    std::size_t rows = 0;
    while (std::getline(csv, line)) rows += !line.empty();
    EXPECT_EQ(rows, readJson(out / "result.json")["iterations"].get<std::size_t>());
}

TEST(Cli, LogLevelRejectsUnknownLevelsAndTakesEqualsBeforeOrAfterTheCommand) {
    const CliRun bad = runUnbolt("--log-level chatty scenarios");
    EXPECT_EQ(bad.code, 2) << bad.output;
    EXPECT_NE(bad.output.find("\"chatty\""), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find("trace, debug, info, warn, error, off"), std::string::npos) << bad.output;
    EXPECT_EQ(runUnbolt("scenarios --log-level=chatty").code, 2);
    EXPECT_EQ(runUnbolt("scenarios --log-level").code, 2);
    for (const char* args : {"--log-level=debug scenarios", "scenarios --log-level=off", "--log-level error scenarios"}) {
        const CliRun r = runUnbolt(args);
        EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
        EXPECT_NE(r.output.find("cross-pin"), std::string::npos) << args;
    }
}

TEST(Cli, RangesPrintAsNumbersAreWritten) {
    const CliRun r = runUnbolt("plan --scenario cross-pin --time-limit 0 --out " + tmp("range").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("must be in [0.001, 1e+07], got 0"), std::string::npos) << r.output;
}

TEST(Cli, ReplayUsageMarksThePathOptional) {
    const CliRun r = runUnbolt("replay --help");
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.output.find("(--scenario NAME | --assembly DIR | --problem FILE.cfg) [--path FILE]"), std::string::npos) << r.output;
}

// As replay does: an SE(3) path does not belong to a translation-only scene.
TEST(Cli, RenderRefusesAnSe3PathOnATranslationOnlyScene) {
    const fs::path d = tmp("render-se3");
    fs::create_directories(d);
    std::ofstream(d / "path.csv") << "x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1\n0,0,5,0,0,0,1\n";
    const std::string args = "--scenario cross-pin --path " + (d / "path.csv").string() + " --out " + (d / "img").string();
    const CliRun r = runUnbolt("render " + args + " --width 32 --height 24");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("translation-only"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "img" / "start.png"));
    EXPECT_EQ(runUnbolt("replay " + args).code, 2);
}

// bfs stopped by its budget returns the closest state it reached as an approximate solution.
TEST(Cli, AnApproximateSolutionIsSavedButNotSolved) {
    const fs::path d = tmp("approximate");
    const CliRun r = runUnbolt("plan --scenario socket --planner bfs --max-checks 500 --seed 3 --out " + d.string());
    ASSERT_EQ(r.code, 1) << r.output;
    const auto j = readJson(d / "result.json");
    ASSERT_EQ(j["status"], "Approximate solution") << j.dump(1);
    EXPECT_FALSE(j["solved"].get<bool>());
    EXPECT_GE(j["path"].size(), 1u);
    EXPECT_GT(j["approximate_goal_distance"].get<double>(), 0.0);
    std::ifstream csv(d / "path.csv");
    std::string line;
    std::size_t lines = 0;
    while (std::getline(csv, line)) lines += !line.empty();
    EXPECT_EQ(lines, 1 + j["path"].size());  // header + every state
}

TEST(Cli, PlanRemovesTheImagesOfAnEarlierRunInItsFolder) {
    const fs::path d = tmp("stale");
    fs::create_directories(d);
    for (const char* f : {"start.png", "end.png", "frame_000.png", "notes.png"}) std::ofstream(d / f) << "old";
    const CliRun r = runUnbolt("plan --scenario cross-pin --planner mabrrt --time-limit 60 --out " + d.string());
    ASSERT_EQ(r.code, 0) << r.output;
    for (const char* f : {"start.png", "end.png", "frame_000.png"}) EXPECT_FALSE(fs::exists(d / f)) << f;
    EXPECT_TRUE(fs::exists(d / "notes.png"));  // not one of ours
    EXPECT_NE(r.output.find("removed      " + (d / "end.png").string()), std::string::npos) << r.output;
}

TEST(Cli, AdaptiveToleranceNamesItsRule) {
    const CliRun r = runUnbolt("info --scenario cross-pin --adaptive-tolerance");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("adaptive: start depth "), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("derived:"), std::string::npos) << r.output;
}

// The summary gives units and says what its counts are: a probe-solved MAB-RRT run says so, short times read
// in ms or us, the tolerance and the motion step carry the scene's unit.
TEST(Cli, PlanSummarySaysUnitsAndWhatItCounts) {
    const fs::path d = tmp("summary");
    const CliRun r = runUnbolt("plan --scenario cross-pin --planner mabrrt --time-limit 60 --out " + d.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const auto j = readJson(d / "result.json");
    EXPECT_NE(r.output.find("tolerance    0.005 mm (penetration depth allowed; the scene's)"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(" mm (half the thinnest solid piece;"), std::string::npos) << r.output;
    const double t = j["time_s"].get<double>();
    const char* unit = t >= 0.1 ? " s, " : t >= 1e-3 ? " ms, " : " us, ";
    const auto result = r.output.find("result       SOLVED");
    ASSERT_NE(result, std::string::npos) << r.output;
    const std::string line = r.output.substr(result, r.output.find('\n', result) - result);
    EXPECT_NE(line.find(unit), std::string::npos) << line;
    EXPECT_EQ(line.find(" 0.000 s"), std::string::npos) << line;
    if (j["iterations"].get<long>() == 0)
        EXPECT_NE(line.find("solved by the probes before the RRT loop, 0 iterations"), std::string::npos) << line;
    else
        EXPECT_NE(line.find(" iterations, "), std::string::npos) << line;
    // A planner other than MAB-RRT counts its tree's vertices, and says so.
    const CliRun bfs = runUnbolt("plan --scenario socket --planner bfs --max-checks 500 --out " + tmp("summary-bfs").string());
    EXPECT_NE(bfs.output.find(" tree vertices, "), std::string::npos) << bfs.output;
}
