#pragma once
// The runs of `unbolt bench` as child processes (each an `unbolt plan` of one run of the grid), `jobs` at a time,
// each appended durably to runs.csv when it ends; a watchdog, the progress line and interruption (CmdBench.cpp).
#include <sys/types.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tools/unbolt/BenchData.h"
#include "tools/unbolt/BenchSlurm.h"

struct rusage;

namespace unbolt::cli::bench {

namespace fs = std::filesystem;

/// One running run.
struct Child {
    pid_t pid = -1;
    RunKey key;
    std::uint32_t seed = 0;
    fs::path dir;
    std::chrono::steady_clock::time_point started;
    bool killedByWatchdog = false;
};

/// The runs of one bench invocation as child processes, `jobs` at a time, each appended to runs.csv when it ends.
class RunPool {
public:
    RunPool(const BenchGrid& grid, fs::path out, std::vector<RunKey> todo, std::size_t already, std::size_t total,
            int jobs)
        : grid_(grid), out_(std::move(out)), todo_(std::move(todo)), already_(already), total_(total), jobs_(jobs) {
        for (const auto& c : grid.cells) sources_[c.cell()] = c;
    }
    /// Counts earlier rows in the success rates of the progress line.
    void count(const RunRow& r) {
        success_[r.key.planner].second++;
        success_[r.key.planner].first += r.solved;
    }
    /// Runs every run of the list, or until an interrupt; returns 130 when interrupted, else 0.
    int run();
    std::size_t finished() const { return finished_; }
    double wallSum() const { return wallSum_; }
    double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

private:
    std::string progressLine() const;
    void finish(const Child& c, int status, const struct rusage& usage);
    void watchdog();
    void stopAll(bool interrupted);

    const BenchGrid& grid_;
    fs::path out_;
    std::vector<RunKey> todo_;
    std::size_t already_, total_;
    int jobs_;
    std::map<std::string, BenchScenario> sources_;        // cell -> where its scene comes from
    std::map<std::string, std::pair<int, int>> success_;  // planner -> solved, runs (this list)
    std::vector<Child> running_;
    std::size_t next_ = 0, finished_ = 0;
    double wallSum_ = 0.0;
    const bool tty_ = ::isatty(2);
    const std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point lastDraw_ = t0_ - std::chrono::seconds(10);
};

}  // namespace unbolt::cli::bench
