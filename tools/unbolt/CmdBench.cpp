// unbolt bench: the paper's protocol (scenarios x planners x runs), each run an `unbolt plan` child process
// (BenchRuns.h), every finished run appended durably to runs.csv, OMPL benchmark logs regenerated from it.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "assets/Scenarios.h"
#include "registry/PlannerParams.h"
#include "registry/PlannerRegistry.h"
#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/BenchData.h"
#include "tools/unbolt/BenchRuns.h"
#include "tools/unbolt/BenchSlurm.h"
#include "tools/unbolt/Commands.h"

namespace unbolt::cli {

namespace fs = std::filesystem;
using namespace bench;

namespace {

const char* kBenchHelp =
    "usage: unbolt bench --scenarios a,b|all|puzzles [--clearances C1,C2,...] [--assemblies DIR] [--problems DIR]\n"
    "                    --planners x,y|all --runs N --time-limit S --out DIR\n"
    "                    [--jobs J] [--shard I/N] [--max-checks N] [--param NAME=VALUE ...]\n"
    "       unbolt bench --sequence LIST --assemblies DIR|NAMES --planners LIST ...   whole disassemblies\n"
    "                    (`unbolt bench --sequence all --help`)\n"
    "       unbolt bench ... --out DIR --slurm [--shards N] [--cpus-per-task C] [--slurm-time T]\n"
    "                    [--partition P] [--sbatch-args=\"A B\"] [--merge] [--dry-run]\n\n"
    "Runs every scenario x planner x run (the paper: its 8 scenarios x 7 planners x 10 x 100 s), each run an\n"
    "`unbolt plan` child process with a seed derived from (scenario, clearance, planner, run), so shards and\n"
    "--jobs give the same runs.\n"
    "Every finished run is appended durably to DIR/runs.csv; running the same command again resumes an\n"
    "interrupted bench without losing or repeating a run. Writes DIR/<scenario>.log, OMPL benchmark logs\n"
    "(`ompl_benchmark_statistics DIR/*.log -d bench.db` gives Planner Arena's database), DIR/bench.json,\n"
    "DIR/settings.json and each run's plan output in DIR/runs/<scenario>/<planner>/<run>/. A scenario at a\n"
    "swept clearance is named <scenario>@<clearance> in the logs, the summary and runs/.\n"
    "runs.csv, one line a run: path_length is the planner's raw path (in SE(3) its translation),\n"
    "simplified_length the final one (simplified, or raw when that was kept), time_s the planning time alone;\n"
    "its last column holds the word end, so a line cut short by a kill is recognised and dropped on resume.\n"
    "The OMPL logs' \"random seed\" is the seed of the log's first run (each run's is its seed property) and\n"
    "their \"MB per run\" the largest resident memory a run of the log measured (unbolt sets no limit).\n\n"
    "  --scenarios LIST     comma-separated built-in scenarios, or all (`unbolt scenarios` lists them), or\n"
    "                       puzzles: the twisting puzzles (`unbolt scenarios --puzzles`), which all leaves out\n"
    "  --clearances LIST    comma-separated clearances (mm): every built-in scenario runs at each of them\n"
    "                       (one above a scenario's maximum is skipped for it); runs.csv's clearance column\n"
    "                       says which. Without it: each scenario's default, the clearance column empty\n"
    "  --assemblies DIR     every subfolder of DIR holding an assembly (0.obj moves, 1.obj ... fixed: the\n"
    "                       Assemble-Them-All layout, e.g. written by `unbolt export`) is a scenario named\n"
    "                       by the subfolder; with or without --scenarios. One that fails to load is named\n"
    "                       in the summary (its runs are recorded as failed) and the others go on\n"
    "  --problems DIR       every OMPL.app .cfg in DIR is a scenario named by its [problem] name, with its own\n"
    "                       time_limit and run_count unless --time-limit / --runs are given; with or without\n"
    "                       --scenarios and --assemblies\n"
    "  --planners LIST      comma-separated planners, or all (`unbolt scenarios --planners`)\n"
    "  --runs N             runs per scenario and planner (a .cfg's run_count without it)\n"
    "  --time-limit S       seconds per run (a .cfg's time_limit without it; must match when resuming)\n"
    "  --max-checks N       each run also stops after N collision checks (`unbolt plan --help`): runs that\n"
    "                       end on it are the same on any machine and load (must match when resuming)\n"    "  --param NAME=VALUE   a parameter of every planner of the list (`unbolt plan --help`; repeatable; each\n"
    "                       planner must declare it; must match when resuming); the OMPL logs list the values\n"
    "  --out DIR            output folder (created; an existing bench there is resumed)\n"
    "  --jobs J             runs at a time (default 1)\n"
    "  --shard I/N          only every N-th run of the list, starting at the I-th (1 <= I <= N), for\n"
    "                       running on N machines; `unbolt bench-merge` combines the outputs\n";

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= s.size()) {
        const auto comma = s.find(',', start);
        const std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (!item.empty()) out.push_back(item);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

std::vector<std::string> pickList(const Args& args, const std::string& option, const std::vector<std::string>& known,
                                  const std::string& what) {
    const auto value = args.get(option);
    if (!value) throw InputError("--" + option, "missing", "give a comma-separated list of " + what + ", or all");
    if (*value == "all") return known;
    std::vector<std::string> out;
    std::string knownText;
    for (const auto& k : known) knownText += (knownText.empty() ? "" : ", ") + k;
    for (const auto& item : splitList(*value)) {
        if (std::find(known.begin(), known.end(), item) == known.end())
            throw InputError("--" + option + " " + item, "unknown " + what.substr(0, what.size() - 1),
                             "known: " + knownText);
        if (std::find(out.begin(), out.end(), item) != out.end())
            throw InputError("--" + option + " " + item, "listed twice");
        out.push_back(item);
    }
    if (out.empty()) throw InputError("--" + option, "empty list", "give at least one, or all");
    return out;
}

/// --clearances: distinct positive numbers (mm).
std::vector<double> parseClearances(const std::optional<std::string>& v) {
    std::vector<double> out;
    if (!v) return out;
    for (const auto& item : splitList(*v)) {
        char* end = nullptr;
        const double c = std::strtod(item.c_str(), &end);
        if (end == item.c_str() || *end != '\0' || !(c > 0.0) || !std::isfinite(c))
            throw InputError("--clearances " + item, "is not a positive number", "e.g. --clearances 0.5,0.1,0.02 (mm)");
        if (std::find(out.begin(), out.end(), c) != out.end())
            throw InputError("--clearances " + item, "listed twice");
        out.push_back(c);
    }
    if (out.empty()) throw InputError("--clearances", "empty list", "e.g. --clearances 0.5,0.1,0.02 (mm)");
    return out;
}

std::pair<int, int> parseShard(const std::optional<std::string>& v) {
    if (!v) return {1, 1};
    int i = 0, n = 0;
    char tail = 0;
    if (std::sscanf(v->c_str(), "%d/%d%c", &i, &n, &tail) != 2 || n < 1 || i < 1 || i > n)
        throw InputError("--shard", "expects I/N with 1 <= I <= N, got \"" + *v + "\"", "e.g. --shard 2/4");
    return {i, n};
}

std::string hostName() {
    char buf[256] = {0};
    if (::gethostname(buf, sizeof buf - 1) != 0) return "UNKNOWN";
    return buf;
}

/// The grid the arguments ask for (scenarios, clearances, assemblies, planners, runs, limits, parameters).
BenchGrid benchGrid(const Args& args) {
    BenchGrid g;
    // "all": the sixteen built-ins; "puzzles": the twisting puzzles; or names from either.
    std::vector<std::string> builtinNames, puzzleNames;
    for (const auto& s : assets::builtinScenarios()) builtinNames.push_back(s.name);
    for (const auto& s : assets::puzzleScenarios()) puzzleNames.push_back(s.name);
    std::vector<std::string> scenarioNames = builtinNames;
    scenarioNames.insert(scenarioNames.end(), puzzleNames.begin(), puzzleNames.end());
    const auto assemblies = args.get("assemblies");
    const auto problemsDir = args.get("problems");
    if (!args.has("scenarios") && !assemblies && !problemsDir)
        throw InputError("--scenarios", "missing",
                         "give a comma-separated list of scenarios, or all, or puzzles, or --assemblies DIR");
    if (args.has("scenarios"))
        g.scenarios = args.get("scenarios") == "all"       ? builtinNames
                      : args.get("scenarios") == "puzzles" ? puzzleNames
                                                           : pickList(args, "scenarios", scenarioNames, "scenarios");
    g.clearances = parseClearances(args.get("clearances"));
    std::vector<std::string> notes;
    if (args.has("scenarios") || assemblies)
        g.cells = selectScenarios(g.scenarios, g.clearances, assemblies ? fs::path(*assemblies) : fs::path(), &notes);
    if (problemsDir) g.problems = addProblemScenarios(*problemsDir, args.has("time-limit"), args.has("runs"), g.cells);
    for (const auto& n : notes) std::fprintf(stderr, "bench: %s\n", n.c_str());
    if (g.cells.empty())
        throw InputError("--clearances", "leaves no scenario to run (every clearance is above every scenario's maximum)",
                         "give smaller clearances (`unbolt scenarios` lists each maximum)");
    if (assemblies) g.assemblies = fs::absolute(*assemblies).lexically_normal().string();
    g.planners = pickList(args, "planners", plannerRegistry().names(), "planners");
    const auto [ownTimeLimits, ownRuns] = g.problems.defaults();  // the .cfg's, where --time-limit/--runs are not given
    if (!args.has("runs") && !ownRuns)
        throw InputError("--runs", "missing", "give the number of runs per scenario and planner");
    g.runs = static_cast<int>(args.integer("runs", ownRuns > 0 ? ownRuns : 1, 1, 1000000));
    if (!args.has("time-limit") && !(ownTimeLimits > 0))
        throw InputError("--time-limit", "missing", "give the seconds per run");
    g.timeLimit = args.number("time-limit", ownTimeLimits > 0 ? ownTimeLimits : 1.0, 1e-3, 1e7);
    g.maxChecks = args.integer("max-checks", 0, 1, std::numeric_limits<long>::max());  // 0: not given
    g.params = parsePlannerParams(args.all("param"));
    return g;
}

/// bench.json as it is to be written: the one in `out` (a resumed bench must keep its time limit, check budget and
/// parameters: runs with others would mix) updated with this grid.
nlohmann::json benchConfig(const fs::path& out, const BenchGrid& grid, const std::string& shard) {
    const fs::path benchJson = out / "bench.json";
    nlohmann::json config;
    if (fs::exists(benchJson)) {
        try {
            std::ifstream in(benchJson);
            config = nlohmann::json::parse(in);
        } catch (const std::exception& e) {
            throw InputError(benchJson.string(), std::string("is not valid JSON: ") + e.what());
        }
        const double previous = config.value("time_limit", grid.timeLimit);
        const auto differs = [&](const std::string& option, const std::string& was) {
            return InputError(option, "differs from the bench already in " + out.string() + " (" + was + ")",
                              "resume with the same " + option + ", or use another --out");
        };
        if (std::abs(previous - grid.timeLimit) > 1e-9 * std::max(1.0, previous))
            throw differs("--time-limit", shortNumber(previous) + " s");
        if (config.value("max_checks", 0L) != grid.maxChecks)
            throw differs("--max-checks", std::to_string(config.value("max_checks", 0L)) + ", 0: none");
        if (config.value("params", nlohmann::json::object()) != nlohmann::json(grid.params))
            throw differs("--param", config.value("params", nlohmann::json::object()).dump());
    } else {
        config["started"] = nowIso();
        config["host"] = hostName();
    }
    config["time_limit"] = grid.timeLimit;
    config["max_checks"] = grid.maxChecks;
    config["params"] = grid.params;
    config["runs"] = std::max(grid.runs, config.value("runs", 0));
    std::vector<std::string> scenarioList;
    nlohmann::json cellList = nlohmann::json::array();
    for (const auto& c : grid.cells) {
        if (std::find(scenarioList.begin(), scenarioList.end(), c.name) == scenarioList.end())
            scenarioList.push_back(c.name);
        nlohmann::json cell = {{"scenario", c.name}};
        if (c.clearance > 0.0) cell["clearance"] = c.clearance;
        if (!c.assembly.empty()) cell["assembly"] = c.assembly.string();
        grid.problems.describe(c.cell(), cell);
        cellList.push_back(cell);
    }
    config["scenarios"] = scenarioList;
    config["cells"] = cellList;
    if (!grid.clearances.empty()) config["clearances"] = grid.clearances;
    if (!grid.assemblies.empty()) config["assemblies"] = grid.assemblies;
    config["planners"] = grid.planners;
    config["shard"] = shard;
    return config;
}

/// Creates `out` and takes its lock: one bench per folder at a time (two would run and record the same runs). The
/// lock dies with the process.
void lockFolder(const fs::path& out) {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw InputError("--out " + out.string(), "cannot create the folder: " + ec.message());
    const int lockFd = ::open((out / ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lockFd < 0 || ::flock(lockFd, LOCK_EX | LOCK_NB) != 0)
        throw InputError("--out " + out.string(), "another `unbolt bench` is running on this folder",
                         "wait for it, or stop it (a stopped bench resumes with the same command)");
}

/// The runs of a shard and which of them runs.csv holds already.
struct Resume {
    std::vector<RunRow> rows;  ///< runs.csv's complete rows
    std::size_t dropped = 0;   ///< lines cut short by a kill, or duplicates
    std::vector<RunKey> list, todo;
};

/// Resume: keeps every complete row of runs.csv, drops lines cut short by a kill, rewrites the file cleanly.
Resume resume(const fs::path& runsCsv, const BenchGrid& grid, int shardIndex, int shardCount) {
    Resume r;
    r.rows = readRunsCsv(runsCsv, &r.dropped);
    writeRunsCsv(runsCsv, r.rows);
    std::set<RunKey> done;
    for (const auto& row : r.rows) done.insert(row.key);
    r.list = grid.problems.keep(runList(grid.cells, grid.planners, grid.runs, shardIndex, shardCount));
    for (const auto& k : r.list)
        if (!done.count(k)) r.todo.push_back(k);
    return r;
}

}  // namespace

int runBench(const std::vector<std::string>& argv) {
    for (const std::string& a : argv)
        if (a == "--sequence" || a.rfind("--sequence=", 0) == 0) return runBenchSequence(argv);
    std::set<std::string> valued = {"scenarios", "clearances", "assemblies", "problems", "planners", "runs", "time-limit",
                                    "max-checks", "out", "jobs", "shard"};
    valued.insert(slurmValuedOptions().begin(), slurmValuedOptions().end());
    const Args args(argv, valued, slurmFlagOptions(), {"param"});
    if (args.help()) {
        std::printf("%s%s", kBenchHelp, kBenchSlurmHelp);
        return 0;
    }
    const BenchGrid grid = benchGrid(args);
    const auto outOpt = args.get("out");
    if (!outOpt) throw InputError("--out", "missing", "name the folder for runs.csv and the logs");
    if (args.flag("slurm")) {
        if (args.has("jobs"))
            throw InputError("--jobs", "does not go with --slurm", "--cpus-per-task sets the runs at a time of each task");
        if (args.has("shard"))
            throw InputError("--shard", "does not go with --slurm", "--shards N sets the shards; each array task runs one");
        return runBenchSlurm(args, grid, *outOpt);
    }
    for (const auto* options : {&slurmValuedOptions(), &slurmFlagOptions()})
        for (const auto& o : *options)
            if (args.has(o)) throw InputError("--" + o, "goes with --slurm", "add --slurm to run the bench on Slurm");
    const int jobs = static_cast<int>(args.integer("jobs", 1, 1, 1024));
    const auto [shardIndex, shardCount] = parseShard(args.get("shard"));
    const fs::path out = *outOpt;
    lockFolder(out);
    const auto config = benchConfig(out, grid, std::to_string(shardIndex) + "/" + std::to_string(shardCount));
    Settings settings = readSettings(out / "settings.json");
    completeSettings(settings, grid.cells, grid.planners, grid.params);  // InputError for a bad --param
    writeFileAtomic(out / "bench.json", config.dump(2) + "\n");
    writeSettings(out / "settings.json", settings);

    const fs::path runsCsv = out / "runs.csv";
    const auto [rows, dropped, list, todo] = resume(runsCsv, grid, shardIndex, shardCount);
    const std::size_t already = list.size() - todo.size();
    std::fprintf(stderr, "bench: %zu runs (%s x %zu planners x %d runs%s), %zu already in %s%s, %zu to go, "
                 "%d at a time, %.3g s each\n",
                 list.size(), gridText(grid.cells).c_str(), grid.planners.size(), grid.runs,
                 shardCount > 1 ? (", shard " + config["shard"].get<std::string>()).c_str() : "", already,
                 runsCsv.c_str(), dropped ? (" (" + std::to_string(dropped) + " incomplete lines dropped)").c_str() : "",
                 todo.size(), jobs, grid.timeLimit);

    LogMeta meta{config.value("host", hostName()), config.value("started", nowIso()), grid.timeLimit,
                 config["runs"].get<int>()};
    auto regenerate = [&]() {
        const auto all = readRunsCsv(runsCsv);
        writeOmplLogs(out, all, settings, meta);
        grid.problems.writeLogs(out, all, settings, meta);  // a .cfg's log carries its own time limit and run count
    };
    if (!rows.empty()) regenerate();  // the logs match runs.csv even if this session is killed too

    RunPool pool(grid, out, todo, already, list.size(), jobs);
    const std::set<RunKey> inList(list.begin(), list.end());
    for (const auto& r : rows)
        if (inList.count(r.key)) pool.count(r);
    const int exitCode = pool.run();
    regenerate();
    std::vector<RunRow> mine;
    for (const auto& r : readRunsCsv(runsCsv))
        if (inList.count(r.key)) mine.push_back(r);
    if (exitCode == 130) {
        std::fprintf(stderr, "bench: interrupted with %zu of %zu runs done; run the same command to resume\n",
                     mine.size(), list.size());
        return exitCode;
    }
    std::printf("%s", summaryTable(mine).c_str());
    std::printf("bench        %zu runs done (%zu this time) in %.1f s wall, %.1f s of run time, %d at a time\n",
                mine.size(), pool.finished(), pool.elapsed(), pool.wallSum(), jobs);
    for (const auto& [name, value] : grid.params) std::printf("parameter    %s = %s\n", name.c_str(), value.c_str());
    std::set<std::string> cells;
    for (const auto& c : grid.cells) cells.insert(c.cell());
    for (const auto& [cell, why] : loadFailures(settings))
        if (cells.count(cell)) std::printf("not loaded   %s: %s\n", cell.c_str(), why.c_str());
    std::printf("wrote        %s, %s/<scenario>.log (%zu OMPL benchmark log%s, one per scenario%s)\n", runsCsv.c_str(),
                out.c_str(), grid.cells.size(), grid.cells.size() == 1 ? "" : "s",
                grid.clearances.empty() ? "" : " and clearance");
    return 0;
}

}  // namespace unbolt::cli
