// `unbolt bench --clearances` (clearance sweeps) and `unbolt bench --assemblies DIR` (a folder of
// Assemble-Them-All assemblies as scenarios): the runs.csv grid, seeds, logs, resume after a kill, shards,
// the Slurm scripts, load failures and bad arguments.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <cstdint>
#include <map>
#include <set>
#include <thread>
#include <vector>

#include "tests/tools/CliTestUtil.h"

namespace fs = std::filesystem;
using namespace unbolt::test;

namespace {

using Row = std::map<std::string, std::string>;

void writeText(const fs::path& f, const std::string& text) {
    fs::create_directories(f.parent_path());
    std::ofstream(f) << text;
}

/// runs.csv as rows of header -> field.
std::vector<Row> readRows(const fs::path& csv) {
    std::vector<Row> out;
    std::istringstream in(readText(csv));
    std::string line;
    std::vector<std::string> header;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::string cell;
        std::istringstream l(line);
        while (std::getline(l, cell, ',')) f.push_back(cell);
        if (!line.empty() && line.back() == ',') f.emplace_back();
        if (header.empty()) {
            header = f;
            continue;
        }
        if (f.size() != header.size()) continue;
        Row r;
        for (std::size_t i = 0; i < f.size(); ++i) r[header[i]] = f[i];
        out.push_back(r);
    }
    return out;
}

std::multiset<std::string> keysOf(const std::vector<Row>& rows) {
    std::multiset<std::string> out;
    for (const auto& r : rows) out.insert(r.at("scenario") + "@" + r.at("clearance") + "," + r.at("planner") + "," + r.at("run"));
    return out;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}

/// Feeds a log to the real ompl_benchmark_statistics; returns the number of runs in the database.
int runsInLog(const fs::path& log) {
    const fs::path db = log.string() + ".db";
    fs::remove(db);
    const CliRun stats = runShell("ompl_benchmark_statistics '" + log.string() + "' -d '" + db.string() + "'");
    EXPECT_EQ(stats.code, 0) << stats.output;
    const CliRun n = runShell("sqlite3 '" + db.string() + "' 'SELECT COUNT(*) FROM runs'");
    EXPECT_EQ(n.code, 0) << n.output;
    fs::remove(db);
    return std::atoi(n.output.c_str());
}

/// The seed benches had before --clearances: FNV-1a of "scenario\nplanner\nrun", 31 bits.
std::uint32_t legacySeed(const std::string& scenario, const std::string& planner, int run) {
    std::uint32_t h = 2166136261u;
    for (unsigned char c : scenario + "\n" + planner + "\n" + std::to_string(run)) {
        h ^= c;
        h *= 16777619u;
    }
    h &= 0x7fffffffu;
    return h == 0 ? 1u : h;
}

/// `unbolt export` of built-in scenarios into DIR/<name>: a folder of assemblies.
fs::path exportAssemblies(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& folders) {
    for (const auto& [name, scenario] : folders) {
        const CliRun r = runUnbolt("export --scenario " + scenario + " --out " + (dir / name).string());
        EXPECT_EQ(r.code, 0) << r.output;
    }
    return dir;
}

}  // namespace

TEST(BenchSweep, EveryScenarioAtEachClearanceWithItsOwnSeedAndLog) {
    const fs::path out = tempDir("sweep"), plain = tempDir("sweep-plain");
    const std::string grid = "--scenarios socket,cross-pin --clearances 0.8,0.2 --planners bfs --runs 2 --time-limit 10 "
                             "--max-checks 3000";
    const CliRun r = runUnbolt("bench " + grid + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    // cross-pin's maximum is 0.5 mm: 0.8 is skipped for it, and said once.
    EXPECT_EQ(count(r.output, "cross-pin: clearance 0.8 mm skipped"), 1u) << r.output;
    const auto rows = readRows(out / "runs.csv");
    EXPECT_EQ(keysOf(rows), (std::multiset<std::string>{"socket@0.8,bfs,0", "socket@0.8,bfs,1", "socket@0.2,bfs,0",
                                                        "socket@0.2,bfs,1", "cross-pin@0.2,bfs,0", "cross-pin@0.2,bfs,1"}));
    std::set<std::string> seeds;
    for (const auto& row : rows) seeds.insert(row.at("seed"));
    EXPECT_EQ(seeds.size(), rows.size()) << "every (scenario, clearance, planner, run) has its own seed";
    // Each run was planned at its clearance: its plan output says so.
    EXPECT_NE(readText(out / "runs" / "socket@0.2" / "bfs" / "0" / "plan.log").find("socket"), std::string::npos);
    for (const char* cell : {"socket@0.8", "socket@0.2", "cross-pin@0.2"})
        EXPECT_EQ(runsInLog(out / (std::string(cell) + ".log")), 2) << cell;
    EXPECT_NE(r.output.find("socket@0.2"), std::string::npos) << r.output;  // its own summary row

    // Resuming finds everything done.
    const CliRun again = runUnbolt("bench " + grid + " --out " + out.string());
    ASSERT_EQ(again.code, 0) << again.output;
    EXPECT_NE(again.output.find("6 already"), std::string::npos) << again.output;

    // Two shards merge into the same runs with the same seeds.
    const fs::path s1 = tempDir("sweep-s1"), s2 = tempDir("sweep-s2"), merged = tempDir("sweep-merged");
    ASSERT_EQ(runUnbolt("bench " + grid + " --shard 1/2 --out " + s1.string()).code, 0);
    ASSERT_EQ(runUnbolt("bench " + grid + " --shard 2/2 --out " + s2.string()).code, 0);
    const CliRun m = runUnbolt("bench-merge --from " + s1.string() + "," + s2.string() + " --out " + merged.string());
    ASSERT_EQ(m.code, 0) << m.output;
    EXPECT_NE(m.output.find("complete"), std::string::npos) << m.output;
    std::map<std::string, std::string> seedOf;
    for (const auto& row : rows) seedOf[*keysOf({row}).begin()] = row.at("seed");
    const auto mergedRows = readRows(merged / "runs.csv");
    EXPECT_EQ(keysOf(mergedRows), keysOf(rows));
    for (const auto& row : mergedRows) EXPECT_EQ(row.at("seed"), seedOf[*keysOf({row}).begin()]);

    // Without --clearances: an empty clearance column and the seeds benches always had.
    ASSERT_EQ(runUnbolt("bench --scenarios socket --planners bfs --runs 1 --time-limit 10 --max-checks 3000 --out " +
                        plain.string()).code,
              0);
    const auto plainRows = readRows(plain / "runs.csv");
    ASSERT_EQ(plainRows.size(), 1u);
    EXPECT_EQ(plainRows[0].at("clearance"), "");
    EXPECT_EQ(plainRows[0].at("seed"), std::to_string(legacySeed("socket", "bfs", 0)));
    EXPECT_TRUE(fs::exists(plain / "socket.log"));
    for (const auto& d : {out, plain, s1, s2, merged}) fs::remove_all(d);
}

TEST(BenchSweep, ReadsRunsCsvFromBeforeTheClearanceColumn) {
    // A bench folder written before --clearances (15 fields a line) resumes: its run is not repeated.
    const fs::path out = tempDir("sweep-legacy");
    fs::create_directories(out);
    const std::string seed = std::to_string(legacySeed("socket", "bfs", 0));
    writeText(out / "runs.csv",
              "scenario,planner,run,seed,solved,status,time_s,iterations,collision_checks,path_length,path_valid,"
              "exit_code,max_rss_kb,wall_s,end\nsocket,bfs,0," + seed + ",1,Exact solution,0.01,5,100,8,1,0,1000,0.1,end\n");
    const CliRun r = runUnbolt("bench --scenarios socket --planners bfs --runs 2 --time-limit 10 --max-checks 3000 --out " +
                               out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("1 already"), std::string::npos) << r.output;
    const auto rows = readRows(out / "runs.csv");
    EXPECT_EQ(keysOf(rows), (std::multiset<std::string>{"socket@,bfs,0", "socket@,bfs,1"}));
    fs::remove_all(out);
}

TEST(BenchAssemblies, EverySubfolderIsAScenarioAndABenchResumesAfterAKill) {
    const fs::path dir = tempDir("assemblies"), out = tempDir("assemblies-bench");
    exportAssemblies(dir, {{"alpha", "socket"}, {"beta", "t-bolt"}});
    writeText(dir / "notes" / "README.txt", "not an assembly\n");  // no meshes: not a scenario
    const std::string args = "--assemblies " + dir.string() + " --planners bfs,rrt --runs 3 --time-limit 0.3 --out " +
                             out.string();
    const fs::path csv = out / "runs.csv";
    std::multiset<std::string> full;
    for (const char* s : {"alpha", "beta"})
        for (const char* p : {"bfs", "rrt"})
            for (int run = 0; run < 3; ++run) full.insert(std::string(s) + "@," + p + "," + std::to_string(run));

    // Killed (-9) after two runs.
    const pid_t pid = ::fork();
    if (pid == 0) {
        const std::string cmd = "exec " + unboltBinary() + " bench " + args + " > " + out.string() + ".log 2>&1";
        ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    bool gotTwo = false;
    for (int i = 0; i < 600 && !gotTwo; ++i) {
        gotTwo = fs::exists(csv) && dataLines(csv).size() >= 2;
        if (!gotTwo) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    ASSERT_TRUE(gotTwo) << readText(out.string() + ".log");
    const std::size_t afterKill = dataLines(csv).size();
    EXPECT_LT(afterKill, full.size()) << "the bench finished before it was killed: the test proves nothing";

    const CliRun resumed = runUnbolt("bench " + args);
    ASSERT_EQ(resumed.code, 0) << resumed.output;
    EXPECT_NE(resumed.output.find(std::to_string(afterKill) + " already"), std::string::npos) << resumed.output;
    EXPECT_EQ(keysOf(readRows(csv)), full);  // 2 scenarios x 2 planners x 3 runs, each exactly once
    EXPECT_EQ(runsInLog(out / "alpha.log"), 6);
    EXPECT_EQ(runsInLog(out / "beta.log"), 6);
    EXPECT_TRUE(fs::exists(out / "runs" / "alpha" / "bfs" / "0" / "result.json"));
    // The runs planned the assemblies: the socket solves with BFS.
    for (const auto& row : readRows(csv))
        if (row.at("scenario") == "alpha" && row.at("planner") == "bfs") {
            EXPECT_EQ(row.at("solved"), "1") << row.at("status");
        }
    const CliRun again = runUnbolt("bench " + args);
    EXPECT_NE(again.output.find("12 already"), std::string::npos) << again.output;
    fs::remove_all(dir);
    fs::remove_all(out);
    fs::remove(out.string() + ".log");
}

TEST(BenchAssemblies, MixesWithBuiltinsAndReportsAFolderThatFailsToLoad) {
    const fs::path dir = tempDir("assemblies-mixed"), out = tempDir("assemblies-mixed-bench");
    exportAssemblies(dir, {{"good", "socket"}});
    writeText(dir / "broken" / "0.obj", "this is not a mesh\n");
    writeText(dir / "broken" / "1.obj", "v 0 0 0\n");
    const CliRun r = runUnbolt("bench --scenarios t-bolt --assemblies " + dir.string() +
                               " --planners bfs --runs 1 --time-limit 10 --max-checks 3000 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("not loaded   broken:"), std::string::npos) << r.output;
    std::map<std::string, Row> byScenario;
    for (const auto& row : readRows(out / "runs.csv")) byScenario[row.at("scenario")] = row;
    ASSERT_EQ(byScenario.size(), 3u) << r.output;
    EXPECT_EQ(byScenario["broken"].at("solved"), "0");
    EXPECT_EQ(byScenario["broken"].at("exit_code"), "2");
    EXPECT_EQ(byScenario["good"].at("solved"), "1") << byScenario["good"].at("status");
    EXPECT_EQ(byScenario["t-bolt"].at("exit_code"), "0");
    for (const char* log : {"good.log", "t-bolt.log", "broken.log"}) EXPECT_TRUE(fs::exists(out / log)) << log;
    fs::remove_all(dir);
    fs::remove_all(out);
}

TEST(BenchAssemblies, SlurmShardScriptsCarryTheSweepAndTheAssemblies) {
    const fs::path dir = tempDir("assemblies-slurm"), out = tempDir("assemblies-slurm-out");
    exportAssemblies(dir, {{"alpha", "socket"}});
    const std::string grid = "--scenarios socket --clearances 0.3 --assemblies " + dir.string() +
                             " --planners bfs --runs 1 --time-limit 10 --max-checks 3000";
    const CliRun dry = runUnbolt("bench " + grid + " --out " + out.string() + " --slurm --shards 1 --dry-run");
    ASSERT_EQ(dry.code, 0) << dry.output;
    EXPECT_NE(dry.output.find("2 runs"), std::string::npos) << dry.output;
    const std::string script = readText(out / "slurm" / "shard.sbatch");
    EXPECT_NE(script.find("--clearances 0.3"), std::string::npos) << script;
    EXPECT_NE(script.find("--assemblies '" + fs::absolute(dir).string() + "'"), std::string::npos) << script;
    EXPECT_NE(readText(out / "slurm" / "merge.sbatch").find("--clearances 0.3"), std::string::npos);
    // The array task's command, run here, then the merge job's: the merged grid is complete.
    const CliRun task = runUnbolt("bench " + grid + " --shard 1/1 --out " + (out / "shards" / "1").string());
    ASSERT_EQ(task.code, 0) << task.output;
    const CliRun merge = runUnbolt("bench " + grid + " --out " + out.string() + " --slurm --shards 1 --merge");
    ASSERT_EQ(merge.code, 0) << merge.output;
    EXPECT_EQ(keysOf(readRows(out / "runs.csv")), (std::multiset<std::string>{"socket@0.3,bfs,0", "alpha@,bfs,0"}));
    fs::remove_all(dir);
    fs::remove_all(out);
}

TEST(BenchSweep, BadArgumentsExitTwoNamingTheArgument) {
    const fs::path out = tempDir("sweep-bad"), empty = tempDir("sweep-empty"), clash = tempDir("sweep-clash");
    fs::create_directories(empty / "nothing-here");
    exportAssemblies(clash, {{"socket", "socket"}});
    const std::string tail = " --planners bfs --runs 1 --time-limit 1 --out " + out.string();
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--scenarios socket --clearances abc", "--clearances abc"},
        {"--scenarios socket --clearances 0", "--clearances 0"},
        {"--scenarios socket --clearances 0.1,0.1", "listed twice"},
        {"--scenarios cross-pin --clearances 0.9", "--clearances"},
        {"--assemblies /nonexistent/assemblies", "/nonexistent/assemblies"},
        {"--assemblies " + empty.string(), "no assembly folder"},
        {"--scenarios socket --assemblies " + clash.string(), "name of a built-in scenario"},
        {"", "--scenarios"},
    };
    for (const auto& [args, mention] : cases) {
        const CliRun r = runUnbolt("bench " + args + tail);
        EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(mention), std::string::npos) << args << "\n" << r.output;
    }
    for (const auto& d : {out, empty, clash}) fs::remove_all(d);
}
