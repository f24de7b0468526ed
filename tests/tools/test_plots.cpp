// Smoke tests of the plotting pipeline: unbolt-figure-data writes the 2-D figures' data and every script in
// tools/plots/ (Debian's python3-matplotlib) turns its input into a non-empty image.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <sstream>

#include "tests/tools/CliTestUtil.h"

namespace fs = std::filesystem;
using namespace unbolt::test;

namespace {
const std::string kPlots = std::string(UNBOLT_SOURCE_DIR) + "/tools/plots/";

void expectImage(const fs::path& f) {
    ASSERT_TRUE(fs::exists(f)) << f;
    EXPECT_GT(fs::file_size(f), 5000u) << f;
}
}  // namespace

TEST(Plots, FigureDataAndTheTwoDimensionalFigures) {
    const fs::path out = tempDir("plots-2d");
    const CliRun data = runShell(std::string(UNBOLT_BINARY_DIR) + "/tools/unbolt-figure-data --time-limit 0.5 --out " +
                                 out.string());
    ASSERT_EQ(data.code, 0) << data.output;
    const std::string csv = readText(out / "scale_search.csv");
    for (const char* env : {"tunnel-5", "tunnel-10", "tunnel-15", "slit", "corner-pocket", "l-corridor"})
        EXPECT_NE(csv.find(std::string(env) + ",1e-06,"), std::string::npos) << env;
    EXPECT_NE(csv.find("tunnel-5,25,"), std::string::npos);

    CliRun r = runShell("/usr/bin/python3 " + kPlots + "scale_search.py " + (out / "scale_search.csv").string() +
                        " --out " + (out / "scale_search.png").string());
    EXPECT_EQ(r.code, 0) << r.output;
    expectImage(out / "scale_search.png");
    r = runShell("/usr/bin/python3 " + kPlots + "tunnels.py " + out.string() + " --out " + (out / "tunnels.png").string());
    EXPECT_EQ(r.code, 0) << r.output;  // exits 1 on a vertex tag it does not know
    // Every edge in a legend entry: the per-tag counts add up to the edges of the file.
    for (const char* file : {"tunnel_5.json: ", "tunnel_10.json: ", "tunnel_15.json: "}) {
        const auto at = r.output.find(file);
        ASSERT_NE(at, std::string::npos) << r.output;
        const std::size_t from = at + std::string(file).size();
        std::istringstream line(r.output.substr(from, r.output.find('\n', from) - from));
        long edges = 0, sum = 0;
        std::string word;
        line >> edges >> word >> word;  // "N edges ="
        while (line >> word)
            if (std::isdigit(static_cast<unsigned char>(word[0]))) sum += std::atol(word.c_str());
        EXPECT_GT(edges, 0) << file;
        EXPECT_EQ(sum, edges) << r.output;
    }
    expectImage(out / "tunnels.png");
    r = runShell("/usr/bin/python3 " + kPlots + "bandit_dynamics.py " + (out / "trace_tunnel_10.csv").string() +
                 " --out " + (out / "bandit.png").string());
    EXPECT_EQ(r.code, 0) << r.output;
    expectImage(out / "bandit.png");
    fs::remove_all(out);
}

TEST(Plots, SuccessRateFromABench) {
    const fs::path out = tempDir("plots-bench");
    const CliRun b = runUnbolt("bench --scenarios socket,t-bolt --planners mabrrt,rrt --runs 1 --time-limit 0.3 --jobs 2 "
                               "--out " + out.string());
    ASSERT_EQ(b.code, 0) << b.output;
    const CliRun r = runShell("/usr/bin/python3 " + kPlots + "success_rate.py " + out.string() + " --out " +
                              (out / "success.png").string());
    EXPECT_EQ(r.code, 0) << r.output;
    expectImage(out / "success.png");
    // The time axis starts below every solved run's time (mabrrt solves these in well under 0.01 s).
    const auto axis = r.output.find("time axis    ");
    ASSERT_NE(axis, std::string::npos) << r.output;
    const double tMin = std::atof(r.output.c_str() + axis + 13);
    std::size_t solved = 0;
    for (const auto& line : dataLines(out / "runs.csv")) {
        std::vector<std::string> f;
        std::istringstream in(line);
        for (std::string cell; std::getline(in, cell, ',');) f.push_back(cell);
        if (f.size() > 6 && f[4] == "1") {
            ++solved;
            EXPECT_LT(tMin, std::atof(f[6].c_str())) << line;
        }
    }
    EXPECT_GT(solved, 0u);
    fs::remove_all(out);
}

TEST(Plots, ClearanceSweepFromABench) {
    const fs::path out = tempDir("plots-sweep");
    // rrt ends on the check budget unsolved: the plot marks those cells.
    const CliRun b = runUnbolt("bench --scenarios t-bolt --clearances 0.5,0.1 --planners bfs,rrt --runs 1 "
                               "--time-limit 5 --max-checks 2000 --jobs 2 --out " + out.string());
    ASSERT_EQ(b.code, 0) << b.output;
    const std::string script = "/usr/bin/python3 " + kPlots + "clearance_sweep.py ";
    const CliRun r = runShell(script + out.string() + " --out " + (out / "sweep.png").string());
    EXPECT_EQ(r.code, 0) << r.output;
    expectImage(out / "sweep.png");
    EXPECT_EQ(runShell(script + "--help").code, 0);
    // A bench without --clearances has nothing to sweep: a clear message, no image.
    const fs::path plain = tempDir("plots-sweep-plain");
    ASSERT_EQ(runUnbolt("bench --scenarios socket --planners bfs --runs 1 --time-limit 5 --max-checks 2000 --out " +
                        plain.string()).code,
              0);
    const CliRun none = runShell(script + plain.string() + " --out " + (plain / "sweep.png").string());
    EXPECT_NE(none.code, 0);
    EXPECT_NE(none.output.find("--clearances"), std::string::npos) << none.output;
    EXPECT_FALSE(fs::exists(plain / "sweep.png"));
    // bench_table.py: a row per scenario and clearance; rrt's unsolved cells say so, bfs (--ours) has a tail.
    const CliRun table = runShell("/usr/bin/python3 " + kPlots + "bench_table.py " + out.string() + " --ours bfs");
    EXPECT_EQ(table.code, 0) << table.output;
    EXPECT_NE(table.output.find("| scenario | bfs | rrt | x best other | tail | simplify |"), std::string::npos)
        << table.output;
    EXPECT_NE(table.output.find("| t-bolt@0.5 | "), std::string::npos) << table.output;
    EXPECT_NE(table.output.find("| t-bolt@0.1 | "), std::string::npos) << table.output;
    EXPECT_NE(table.output.find("0/1, none"), std::string::npos) << table.output;
    EXPECT_NE(table.output.find(" s | 0/1, none | - | 1 | "), std::string::npos) << table.output;
    // success_rate.py draws a panel per scenario and clearance.
    const CliRun success = runShell("/usr/bin/python3 " + kPlots + "success_rate.py " + out.string() + " --out " +
                                    (out / "success.png").string());
    EXPECT_EQ(success.code, 0) << success.output;
    expectImage(out / "success.png");
    fs::remove_all(out);
    fs::remove_all(plain);
}

TEST(Plots, FigureDataBadArgumentExitsTwo) {
    const CliRun r = runShell(std::string(UNBOLT_BINARY_DIR) + "/tools/unbolt-figure-data --out /tmp/x --seed abc");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("--seed"), std::string::npos) << r.output;
}
