// End-to-end tests of `unbolt bench` and `unbolt bench-merge`: OMPL logs that the real
// ompl_benchmark_statistics accepts, kill-and-resume without lost or repeated runs, shards, bad arguments.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <set>
#include <thread>
#include <vector>

#include "tests/tools/CliTestUtil.h"

namespace fs = std::filesystem;
using namespace unbolt::test;

namespace {

// A tiny grid: one scenario, two planners, short runs (each child loads the scene and plans ~0.3 s).
const std::string kGrid = "--scenarios socket --planners mabrrt,rrt --time-limit 0.3";

std::multiset<std::string> keys(const fs::path& csv) {
    std::multiset<std::string> out;
    for (const auto& l : dataLines(csv)) {
        std::istringstream in(l);
        std::string s, p, r;
        std::getline(in, s, ',');
        std::getline(in, p, ',');
        std::getline(in, r, ',');
        out.insert(s + "," + p + "," + r);
    }
    return out;
}

std::multiset<std::string> fullGrid(int runs) {
    std::multiset<std::string> out;
    for (const char* p : {"mabrrt", "rrt"})
        for (int r = 0; r < runs; ++r) out.insert(std::string("socket,") + p + "," + std::to_string(r));
    return out;
}

// Runs the real ompl_benchmark_statistics on the logs, returns the number of runs in the database.
int runsInDatabase(const fs::path& dir, const std::string& where = "") {
    const fs::path db = dir / "bench.db";
    fs::remove(db);
    const CliRun stats = runShell("ompl_benchmark_statistics " + (dir / "socket.log").string() + " -d " + db.string());
    EXPECT_EQ(stats.code, 0) << stats.output;
    const CliRun count = runShell("sqlite3 " + db.string() + " 'SELECT COUNT(*) FROM runs" + where + "'");
    EXPECT_EQ(count.code, 0) << count.output;
    return std::atoi(count.output.c_str());
}

pid_t spawnBench(const std::string& args, const fs::path& log) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const std::string cmd = "exec " + unboltBinary() + " bench " + args + " > " + log.string() + " 2>&1";
        ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    return pid;
}

// Waits until runs.csv holds at least `n` runs (or the bench ended); true if it got there.
bool waitForRuns(const fs::path& csv, std::size_t n, pid_t pid) {
    for (int i = 0; i < 600; ++i) {
        if (fs::exists(csv) && dataLines(csv).size() >= n) return true;
        if (::waitpid(pid, nullptr, WNOHANG) == pid) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

}  // namespace

TEST(Bench, LogIsAcceptedByOmplBenchmarkStatisticsWithEveryRun) {
    const fs::path out = tempDir("bench-log");
    const CliRun r = runUnbolt("bench " + kGrid + " --runs 2 --jobs 2 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(keys(out / "runs.csv"), fullGrid(2));
    ASSERT_TRUE(fs::exists(out / "socket.log"));
    EXPECT_EQ(runsInDatabase(out), 4);
    EXPECT_EQ(runsInDatabase(out, " JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id WHERE "
                                  "plannerConfigs.name = \"geometric_mabrrt\""),
              2);
    // The database carries the planners' declared parameters and the run properties Planner Arena uses.
    const CliRun settings = runShell("sqlite3 " + (out / "bench.db").string() +
                                     " 'SELECT settings FROM plannerConfigs WHERE name = \"geometric_mabrrt\"'");
    EXPECT_NE(settings.output.find("batch_size = 64"), std::string::npos) << settings.output;
    const CliRun cols = runShell("sqlite3 " + (out / "bench.db").string() +
                                 " 'SELECT time, solved, status, memory, seed FROM runs LIMIT 1'");
    EXPECT_EQ(cols.code, 0) << cols.output;
    fs::remove_all(out);
}

TEST(Bench, SimplifiedLengthAndTimeFillOmplsColumnsAndRunsCsv) {
    // Runs that solve (socket, 1 mm clearance, a check budget so the result is the same under any load).
    const fs::path out = tempDir("bench-simplified");
    const CliRun r = runUnbolt("bench --scenarios socket --planners mabrrt --runs 2 --time-limit 600 "
                               "--max-checks 2000000 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string csv = readText(out / "runs.csv");
    EXPECT_NE(csv.find(",simplified_length,simplification_time_s,clearance,end\n"), std::string::npos) << csv;
    EXPECT_EQ(runsInDatabase(out), 2);
    // OMPL's own column names: "simplified solution length REAL", "simplification time REAL".
    const CliRun q = runShell("sqlite3 -separator ' ' " + (out / "bench.db").string() +
                              " 'SELECT solved, solution_length, simplified_solution_length, simplification_time, time "
                              "FROM runs'");
    ASSERT_EQ(q.code, 0) << q.output;
    std::istringstream rows(q.output);
    int n = 0, solved = 0;
    double raw = 0, simplified = -1, simplifyTime = -1, time = 0;
    while (rows >> solved >> raw >> simplified >> simplifyTime >> time) {
        ++n;
        EXPECT_EQ(solved, 1);
        EXPECT_GT(simplified, 0.0);
        EXPECT_LE(simplified, raw);
        EXPECT_GE(simplifyTime, 0.0);
    }
    EXPECT_EQ(n, 2) << q.output;  // both rows have every column filled (an empty one stops the parse)
    fs::remove_all(out);
}

TEST(Bench, KilledMidwayAndRestartedEndsWithExactlyTheFullSetOfRuns) {
    const fs::path out = tempDir("bench-kill");
    const std::string args = kGrid + " --runs 4 --out " + out.string();
    const fs::path csv = out / "runs.csv";

    // Ctrl-C: the bench stops its runs, keeps what finished, exits 130.
    pid_t pid = spawnBench(args, out.string() + ".log1");
    ASSERT_TRUE(waitForRuns(csv, 1, pid)) << readText(out.string() + ".log1");
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130) << readText(out.string() + ".log1");
    const std::size_t afterInterrupt = dataLines(csv).size();
    EXPECT_GE(afterInterrupt, 1u);
    EXPECT_LT(afterInterrupt, 8u);

    // kill -9 (as a power loss would): no chance to clean up; plus a line cut short mid-write.
    pid = spawnBench(args, out.string() + ".log2");
    ASSERT_TRUE(waitForRuns(csv, afterInterrupt + 1, pid)) << readText(out.string() + ".log2");
    // Meanwhile a second bench on the same folder is refused (it would run the same runs).
    const CliRun concurrent = runUnbolt("bench " + args);
    EXPECT_EQ(concurrent.code, 2) << concurrent.output;
    EXPECT_NE(concurrent.output.find("another"), std::string::npos) << concurrent.output;
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    const std::size_t afterKill = dataLines(csv).size();
    EXPECT_LT(afterKill, 8u) << "the bench finished before it was killed: the test proves nothing";
    {
        std::ofstream append(csv, std::ios::app);
        append << "socket,rrt,3,12345,0,Time";  // no newline: a write cut short
    }

    const CliRun resumed = runUnbolt("bench " + args);
    ASSERT_EQ(resumed.code, 0) << resumed.output;
    EXPECT_EQ(keys(csv), fullGrid(4));  // every run exactly once
    EXPECT_EQ(dataLines(csv).size(), 8u);
    EXPECT_EQ(runsInDatabase(out), 8);

    // Running it again finds nothing to do.
    const CliRun again = runUnbolt("bench " + args);
    ASSERT_EQ(again.code, 0) << again.output;
    EXPECT_NE(again.output.find("8 already"), std::string::npos) << again.output;
    EXPECT_EQ(dataLines(csv).size(), 8u);
    fs::remove_all(out);
    fs::remove(out.string() + ".log1");
    fs::remove(out.string() + ".log2");
}

TEST(Bench, ShardsMergeIntoTheFullGridWithTheSameSeeds) {
    const fs::path a = tempDir("bench-shard1"), b = tempDir("bench-shard2"), m = tempDir("bench-merged");
    ASSERT_EQ(runUnbolt("bench " + kGrid + " --runs 2 --shard 1/2 --out " + a.string()).code, 0);
    ASSERT_EQ(runUnbolt("bench " + kGrid + " --runs 2 --shard 2/2 --out " + b.string()).code, 0);
    EXPECT_EQ(dataLines(a / "runs.csv").size(), 2u);
    EXPECT_EQ(dataLines(b / "runs.csv").size(), 2u);
    const CliRun merged = runUnbolt("bench-merge --from " + a.string() + "," + b.string() + " --out " + m.string());
    ASSERT_EQ(merged.code, 0) << merged.output;
    EXPECT_NE(merged.output.find("complete"), std::string::npos) << merged.output;
    EXPECT_EQ(keys(m / "runs.csv"), fullGrid(2));
    EXPECT_EQ(runsInDatabase(m), 4);

    // The seed of a run does not depend on the shard: an unsharded bench of one run agrees.
    const fs::path single = tempDir("bench-single");
    ASSERT_EQ(runUnbolt("bench --scenarios socket --planners mabrrt --runs 1 --time-limit 0.3 --out " +
                        single.string()).code,
              0);
    const auto seedOf = [](const std::string& line) {
        std::istringstream in(line);
        std::string f;
        for (int i = 0; i < 4; ++i) std::getline(in, f, ',');
        return f;
    };
    std::string shardSeed;
    for (const auto& l : dataLines(m / "runs.csv"))
        if (l.rfind("socket,mabrrt,0,", 0) == 0) shardSeed = seedOf(l);
    ASSERT_EQ(dataLines(single / "runs.csv").size(), 1u);
    EXPECT_EQ(seedOf(dataLines(single / "runs.csv")[0]), shardSeed);
    for (const auto& d : {a, b, m, single}) fs::remove_all(d);
}

TEST(Bench, NewCommandsHaveHelp) {
    for (const char* cmd : {"bench", "bench-merge", "render"}) {
        const CliRun r = runUnbolt(std::string(cmd) + " --help");
        EXPECT_EQ(r.code, 0) << cmd;
        EXPECT_NE(r.output.find(std::string("usage: unbolt ") + cmd), std::string::npos) << cmd << r.output;
    }
    const CliRun r = runUnbolt("--help");
    for (const char* cmd : {"bench ", "bench-merge ", "render "}) EXPECT_NE(r.output.find(cmd), std::string::npos) << cmd;
}

TEST(Bench, BadArgumentsExitTwoNamingTheArgument) {
    const fs::path out = tempDir("bench-bad");
    const std::string o = " --out " + out.string();
    struct Case {
        std::string args, mention;
    };
    const std::vector<Case> cases = {
        {"bench --scenarios nope --planners rrt --runs 1 --time-limit 1" + o, "nope"},
        {"bench --scenarios socket --planners nope --runs 1 --time-limit 1" + o, "nope"},
        {"bench --scenarios socket --planners rrt --runs abc --time-limit 1" + o, "--runs"},
        {"bench --scenarios socket --planners rrt --runs 0 --time-limit 1" + o, "--runs"},
        {"bench --scenarios socket --planners rrt --runs 1 --time-limit -1" + o, "--time-limit"},
        {"bench --scenarios socket --planners rrt --runs 1" + o, "--time-limit"},
        {"bench --planners rrt --runs 1 --time-limit 1" + o, "--scenarios"},
        {"bench --scenarios socket --planners rrt --runs 1 --time-limit 1", "--out"},
        {"bench --scenarios socket --planners rrt --runs 1 --time-limit 1 --jobs 0" + o, "--jobs"},
        {"bench --scenarios socket --planners rrt --runs 1 --time-limit 1 --shard 3/2" + o, "--shard"},
        {"bench --scenarios socket --planners rrt --runs 1 --time-limit 1 --shard x" + o, "--shard"},
        {"bench --scenarios socket --planners rrt --runs 1 --time-limit 1 --frobnicate" + o, "--frobnicate"},
        {"bench-merge --out " + out.string(), "--from"},
        {"bench-merge --from /nonexistent/bench --out " + out.string(), "/nonexistent/bench"},
        {"bench-merge --from " + out.string(), "--out"},
        {"bench-merge --from x --out y --bogus", "--bogus"},
    };
    for (const auto& c : cases) {
        const CliRun r = runUnbolt(c.args);
        EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.mention), std::string::npos) << c.args << "\n" << r.output;
    }
    // Resuming with another time limit would mix runs of two protocols.
    ASSERT_EQ(runUnbolt("bench --scenarios socket --planners rrt --runs 1 --time-limit 0.2" + o).code, 0);
    const CliRun r = runUnbolt("bench --scenarios socket --planners rrt --runs 1 --time-limit 5" + o);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("--time-limit"), std::string::npos) << r.output;
    fs::remove_all(out);
}

// What a user reads of a bench: the grid counted as scenarios x clearances, the logs named, a table whose
// columns line up, and OMPL logs that carry a run's real seed, the measured memory and distinct status names.
TEST(Bench, SummaryAndLogsSayWhatTheyHold) {
    const fs::path out = tempDir("bench-words");
    const CliRun r = runUnbolt("bench --scenarios socket --clearances 0.8,0.5,0.2 --planners mabrrt --runs 1 "
                               "--time-limit 0.3 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("(1 scenario x 3 clearances x 1 planners x 1 runs)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(3 OMPL benchmark logs, one per scenario and clearance)"), std::string::npos) << r.output;
    // The table: every line of it as long as its header.
    std::istringstream table(r.output.substr(r.output.find("solved/runs")));
    std::string header, line;
    std::getline(table, header);
    for (int i = 0; i < 3 && std::getline(table, line); ++i) EXPECT_EQ(line.size(), header.size()) << line;

    const auto rows = dataLines(out / "runs.csv");
    ASSERT_EQ(rows.size(), 3u);
    std::string seed;  // of the run at 0.8 mm: runs.csv's fields are scenario,planner,run,seed,...,clearance,end
    for (const auto& row : rows) {
        std::vector<std::string> f;
        std::istringstream in(row);
        for (std::string cell; std::getline(in, cell, ',');) f.push_back(cell);
        ASSERT_GE(f.size(), 4u) << row;
        if (f[f.size() - 2] == "0.8") seed = f[3];
    }
    ASSERT_FALSE(seed.empty());
    const std::string log = readText(out / "socket@0.8.log");
    ASSERT_FALSE(log.empty());
    EXPECT_NE(log.find("\n" + seed + " is the random seed\n"), std::string::npos) << log;
    EXPECT_EQ(log.find("\n0 is the random seed\n"), std::string::npos);
    const auto mb = log.find(" MB per run\n");
    ASSERT_NE(mb, std::string::npos);
    EXPECT_GT(std::atol(log.c_str() + log.rfind('\n', mb) + 1), 0) << log;
    const auto status = log.find("\nstatus|");
    ASSERT_NE(status, std::string::npos);
    std::istringstream names(log.substr(status + 8, log.find('\n', status + 1) - status - 8));
    std::set<std::string> seen;
    for (std::string name; std::getline(names, name, '|');) EXPECT_TRUE(seen.insert(name).second) << name;
    fs::remove_all(out);
}
