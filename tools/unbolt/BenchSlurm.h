#pragma once
// `unbolt bench ... --slurm`: the bench grid as one Slurm job array, one array task per shard, and a
// dependent job that merges the shards (CmdBenchSlurm.cpp).
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "registry/PlannerParams.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/BenchData.h"
#include "tools/unbolt/OmplAppCli.h"

namespace unbolt::cli {

/// What a bench runs: every scenario x planner x run, each run with this time limit.
struct BenchGrid {
    std::vector<std::string> scenarios, planners;
    int runs = 1;
    double timeLimit = 1.0;
    long maxChecks = 0;  ///< plan --max-checks of every run; 0: none
    std::vector<double> clearances;       ///< --clearances (empty: none)
    std::string assemblies;               ///< --assemblies folder, absolute (empty: none)
    std::vector<bench::BenchScenario> cells;  ///< what scenarios, clearances and assemblies expand to
    PlannerParams params;                 ///< plan --param of every run (every planner of the list declares them)
    ProblemBench problems;                ///< --problems: the .cfg scenarios' own time limits and run counts
};

/// The --help text of the Slurm options.
extern const char* kBenchSlurmHelp;
/// Options of `unbolt bench` that only go with --slurm (valued, then flags).
const std::set<std::string>& slurmValuedOptions();
const std::set<std::string>& slurmFlagOptions();

/// Submits the grid to Slurm (or with --merge, merges the shards here), as --help describes.
int runBenchSlurm(const Args& args, const BenchGrid& grid, const std::filesystem::path& out);

}  // namespace unbolt::cli
