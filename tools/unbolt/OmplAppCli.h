#pragma once
// The command line's OMPL.app parts: --problem FILE.cfg, plan --insert, plan --export-omplapp, export --omplapp,
// reading .path files, bench --problems DIR.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/AssemblyFolder.h"
#include "core/Problem.h"
#include <nlohmann/json_fwd.hpp>
#include <ompl/base/Planner.h>
#include "tools/unbolt/BenchData.h"
#include "tools/unbolt/PlanPipeline.h"

namespace unbolt::cli {

class Args;

/// Loads an OMPL.app .cfg, its [planner] names mapped to the registry's planners; warns (stderr) of the names
/// unbolt has no planner for.
std::shared_ptr<Scene> loadProblemFile(const std::string& file, const LoadOptions& options);

/// plan --problem: the parameters `request.planner` plans with. The [planner] options of the .cfg's first instance
/// of that planner (OMPL.app writes OMPL's parameter names: range, goal_bias, border_fraction, ..., which unbolt's
/// OMPL planners declare as they are, and MAB-RRT for range and goal_bias, beside its own --param names), under
/// the command line's --param, which win. InputError naming FILE:LINE: [planner] NAME.OPTION for an option the
/// planner does not declare or a value it refuses. Warns (stderr) of the later instances of the same planner (one
/// instance is planned) and of an option the command line overrides. Without a .cfg: request.params.
PlannerParams problemPlannerParams(const ExtractionProblem& problem, const PlanRequest& request);

/// plan --insert on a built-in: the scene with the start at the extracted pose (the end of the scenario's
/// reference path) and the goal the assembled pose. InputError without --scenario.
std::shared_ptr<const Scene> insertionScene(const Args& args, const std::shared_ptr<const Scene>& scene);

/// The planner that plans `problem` (a goal pose) for plan --insert: `planner` itself (--insert-direction
/// forward), or (reverse, the default) `planner` extracting the part from the assembled pose to "disassembled",
/// a straight motion or RRT-Connect on to the extracted pose, the whole path reversed (ReversedPlanner).
ompl::base::PlannerPtr insertionPlanner(const Args& args, ompl::base::PlannerPtr planner,
                                        const ExtractionProblem& problem);

/// Reads a path file for replay and render: OMPL.app's .path (by extension) in the scene's OMPL.app frame;
/// std::nullopt for any other extension (the caller reads its own formats).
std::optional<std::vector<Pose>> readOmplAppPathFile(const std::string& file, const Scene& scene, bool rotation);

/// Writes the path as OMPL.app's .path (plan --export-omplapp FILE).
void writeOmplAppPathFile(const std::string& file, const std::vector<Pose>& path, const Scene& scene);

/// Lines for `info` on a .cfg problem: its planners (mapped, unmapped), the keys read but not used, the frame.
std::string describeOmplApp(const Scene& scene);

/// Whether a scenario source is an OMPL.app problem file (.cfg) rather than an assembly folder.
bool isProblemFile(const std::filesystem::path& source);

/// bench --problems: the .cfg scenarios' own time limits and run counts, by cell name.
struct ProblemBench {
    std::filesystem::path folder;  ///< --problems DIR, absolute (empty: none)
    bool timeLimitGiven = false, runsGiven = false;  ///< --time-limit / --runs given: they apply to every problem
    std::map<std::string, double> timeLimits;
    std::map<std::string, int> runs;
    /// The options that give a bench command (a Slurm array task, the merge) the same problems: "--problems DIR",
    /// and --time-limit / --runs only where the command line gave them (else each .cfg's own apply there too).
    /// `quote` shell-quotes a word; `timeLimit` is the grid's, as text.
    std::string benchArgs(const std::function<std::string(const std::string&)>& quote, int gridRuns,
                          const std::string& gridTimeLimit) const;
    /// After `bench --slurm --merge` into `out` (runs.csv, settings.json, bench.json written): the logs of the .cfg
    /// scenarios rewritten with their own time limit and run count, as a local bench writes them.
    void rewriteMergedLogs(const std::filesystem::path& out) const;
    /// The largest own time limit and run count (0 when none): the bench's when --time-limit / --runs are not given.
    std::pair<double, int> defaults() const;
    double timeLimit(const std::string& cell, double fallback) const;
    /// The runs of `list` within their scenario's own run count.
    std::vector<bench::RunKey> keep(std::vector<bench::RunKey> list) const;
    /// Adds "time_limit" and "runs" to a cell's bench.json entry when it has its own.
    void describe(const std::string& cell, nlohmann::json& entry) const;
    /// Rewrites the OMPL log of every scenario with its own settings, with those in its header.
    void writeLogs(const std::filesystem::path& dir, const std::vector<bench::RunRow>& rows,
                   const bench::Settings& settings, const bench::LogMeta& meta) const;
};

/// bench --problems DIR: appends one scenario per .cfg of the folder (sorted by file name), named by its [problem]
/// name (so the OMPL logs and Planner Arena show OMPL.app's problem names), its source the .cfg (loadAssembly and
/// `plan --problem` read it); returns their own time_limit and run_count, except where `timeLimitGiven` /
/// `runsGiven` (the command line's then apply). Only the text is read here (a problem whose meshes fail to load is
/// reported like a failing assembly). InputError for a folder without .cfg files, a bad .cfg, or a name already
/// taken by another scenario.
ProblemBench addProblemScenarios(const std::string& folder, bool timeLimitGiven, bool runsGiven,
                                 std::vector<bench::BenchScenario>& cells);

}  // namespace unbolt::cli
