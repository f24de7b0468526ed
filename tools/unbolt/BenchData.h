#pragma once
// The data of `unbolt bench` and `unbolt bench-merge`: the run list, runs.csv (one durable line per
// finished run; the resume key is scenario,clearance,planner,run), bench.json (the configuration), settings.json
// (every planner's declared parameters per scenario) and the OMPL benchmark logs regenerated from them.
//
// OMPL log format: what ompl::tools::Benchmark::saveResultsToStream writes (OMPL 1.5) and
// ompl_benchmark_statistics parses into the SQLite database Planner Arena reads.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <tuple>
#include <string>
#include <vector>

#include "registry/PlannerParams.h"

namespace unbolt::cli::bench {

/// The name of a scenario at a swept clearance: "t-bolt@0.05", or the scenario's name when clearance is 0.
std::string cellName(const std::string& scenario, double clearance);

/// One run of the grid.
struct RunKey {
    std::string scenario, planner;
    int run = 0;
    /// The --clearances value the run's scenario was built with (mm); 0: none (the built-in scenario's
    /// default clearance, or an assembly as it is).
    double clearance = 0.0;
    bool operator<(const RunKey& o) const {
        return std::tie(scenario, clearance, planner, run) < std::tie(o.scenario, o.clearance, o.planner, o.run);
    }
    bool operator==(const RunKey& o) const {
        return scenario == o.scenario && clearance == o.clearance && planner == o.planner && run == o.run;
    }
    /// Scenario and clearance: the name of its OMPL log, settings, summary row and runs/ folder.
    std::string cell() const { return cellName(scenario, clearance); }
    std::string str() const { return cell() + "/" + planner + "/" + std::to_string(run); }
};

/// The seed of a run: a hash of (scenario, clearance, planner, run), the same on every machine, shard and
/// --jobs. Without a clearance it is the hash of (scenario, planner, run) benches had before --clearances.
std::uint32_t runSeed(const RunKey& key);

/// One scenario of a bench: a built-in scenario (at a clearance, or its default), or an assembly folder.
struct BenchScenario {
    std::string name;                ///< built-in scenario name, or the assembly's subfolder name
    double clearance = 0.0;          ///< mm; 0: the default (always 0 for an assembly)
    std::filesystem::path assembly;  ///< the assembly folder; empty for a built-in scenario
    std::string cell() const { return cellName(name, clearance); }
};

/// The scenarios of a bench: every built-in of `builtins` at every clearance of `clearances` (or at its
/// default when the list is empty; a clearance above a scenario's maximum is skipped and named in
/// `notes`), then, when `assemblies` is not empty, every subfolder of it holding a numbered mesh file
/// (0.obj, 1.stl, ... : the Assemble-Them-All layout), sorted by name. Throws InputError for a missing
/// folder, one without assembly subfolders, or an assembly named like one of `builtins`.
std::vector<BenchScenario> selectScenarios(const std::vector<std::string>& builtins, const std::vector<double>& clearances,
                                           const std::filesystem::path& assemblies, std::vector<std::string>* notes);

/// The full grid, run-major (run 0 of every scenario x planner first, then run 1, ...), so an interrupted
/// bench has early results in every cell. A shard i of n (1-based) takes the runs whose index % n == i - 1.
std::vector<RunKey> runList(const std::vector<BenchScenario>& scenarios, const std::vector<std::string>& planners,
                            int runs, int shardIndex = 1, int shardCount = 1);
/// The same for built-in scenarios at their default clearance.
std::vector<RunKey> runList(const std::vector<std::string>& scenarios, const std::vector<std::string>& planners,
                            int runs, int shardIndex = 1, int shardCount = 1);

/// The longest a run may take before the bench's watchdog kills it as a crash: 1.5 x the time limit + 60 s
/// (loading the scene, re-validating and writing the outputs). Also the per-run budget of a Slurm shard.
double runWallBound(double timeLimit);

/// The running unbolt executable (/proc/self/exe): what bench runs as its children and Slurm runs as tasks.
std::string selfExe();

/// Local time as 2024-01-31T12:00:00, for bench.json and the logs.
std::string nowIso();

/// One finished run: a row of runs.csv.
struct RunRow {
    RunKey key;
    std::uint32_t seed = 0;
    bool solved = false;
    std::string status;     ///< the plan's status ("Exact solution", "Timeout", "invalid-start", ...) or "crash: ..."
    double timeS = 0.0;     ///< planning time reported by the plan (wall time of the child for a crash)
    long long iterations = 0;
    long long collisionChecks = 0;
    double pathLength = 0.0;  ///< the planner's (raw) path, OMPL's "solution length"
    /// The final path after `plan`'s simplification ("simplified solution length") and the time it took
    /// ("simplification time"); NaN when no simplification ran.
    double simplifiedLength = std::nan("");
    double simplificationTimeS = std::nan("");
    bool pathValid = false;  ///< the plan's re-validation passed (false when no path)
    int exitCode = 0;        ///< the child's exit code, or 128 + signal
    long long maxRssKb = 0;  ///< peak resident memory of the child
    double wallS = 0.0;      ///< wall time of the child (scene loading included)
};

extern const char* kRunsCsvHeader;
std::string toCsvLine(const RunRow& row);
/// Parses a runs.csv line; nullopt for the header, a truncated or a malformed line.
std::optional<RunRow> parseCsvLine(const std::string& line);

/// Reads runs.csv: valid rows in file order, the first of duplicate keys only. `dropped` counts lines
/// that were malformed (a line cut short by a kill) or duplicates. A missing file is an empty list.
std::vector<RunRow> readRunsCsv(const std::filesystem::path& file, std::size_t* dropped = nullptr);
/// Rewrites runs.csv atomically with these rows (header first).
void writeRunsCsv(const std::filesystem::path& file, const std::vector<RunRow>& rows);

/// OMPL status enum index of a row (PlannerStatus::StatusType, plus unbolt's own values after them).
int statusEnumValue(const RunRow& row);

/// Planner parameters (declareParam names -> values) per scenario and planner, and per scenario the
/// problem description, as written into the logs.
struct Settings {
    std::map<std::string, std::map<std::string, std::map<std::string, std::string>>> params;
    std::map<std::string, std::string> setup;
};
Settings readSettings(const std::filesystem::path& file);
void writeSettings(const std::filesystem::path& file, const Settings& settings);
/// Adds the settings of the scenarios and planners not present yet (builds each problem once), keyed by
/// cell(), with `params` set on each planner (InputError when one does not take them, see setPlannerParams). A
/// scenario that fails to load gets the setup "failed to load: <why>" (retried next time).
void completeSettings(Settings& settings, const std::vector<BenchScenario>& scenarios,
                      const std::vector<std::string>& planners, const PlannerParams& params = {});
/// The scenarios whose settings say they failed to load: cell -> why.
std::map<std::string, std::string> loadFailures(const Settings& settings);

/// Experiment-wide facts for the log header.
struct LogMeta {
    std::string host, startedIso;
    double timeLimit = 0.0;
    int runsPerPlanner = 0;
};

/// Writes DIR/<scenario>.log (atomically) for every scenario with rows; returns the files written.
std::vector<std::filesystem::path> writeOmplLogs(const std::filesystem::path& dir, const std::vector<RunRow>& rows,
                                                 const Settings& settings, const LogMeta& meta);

/// The grid's scenarios as a user counts them: "2 scenarios", "1 scenario x 3 clearances".
std::string gridText(const std::vector<BenchScenario>& cells);

/// Prints the success table (scenario x planner: solved/runs, median time of the solved).
std::string summaryTable(const std::vector<RunRow>& rows);

}  // namespace unbolt::cli::bench
