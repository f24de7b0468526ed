// unbolt bench: the paper's protocol (scenarios x planners x runs), each run an `unbolt plan` child process,
// every finished run appended durably to runs.csv, OMPL benchmark logs regenerated from it.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "assets/Scenarios.h"
#include "baselines/PlannerRegistry.h"
#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/BenchData.h"
#include "tools/unbolt/OmplAppCli.h"
#include "tools/unbolt/BenchSlurm.h"
#include "tools/unbolt/Commands.h"

namespace unbolt::cli {

namespace fs = std::filesystem;
using namespace bench;

namespace {

const char* kBenchHelp =
    "usage: unbolt bench --scenarios a,b|all [--clearances C1,C2,...] [--assemblies DIR] [--problems DIR]\n"
    "                    --planners x,y|all --runs N --time-limit S --out DIR\n"
    "                    [--jobs J] [--shard I/N] [--max-checks N]\n"
    "       unbolt bench ... --out DIR --slurm [--shards N] [--cpus-per-task C] [--slurm-time T]\n"
    "                    [--partition P] [--sbatch-args=\"A B\"] [--merge] [--dry-run]\n\n"
    "Runs every scenario x planner x run (the paper: its 8 scenarios x 7 planners x 10 x 100 s), each run an\n"
    "`unbolt plan` child process with a seed derived from (scenario, clearance, planner, run), so shards and\n"
    "--jobs give the same runs.\n"
    "Every finished run is appended durably to DIR/runs.csv; running the same command again resumes an\n"
    "interrupted bench without losing or repeating a run. Writes DIR/<scenario>.log, OMPL benchmark logs\n"
    "(`ompl_benchmark_statistics DIR/*.log -d bench.db` gives Planner Arena's database), DIR/bench.json,\n"
    "DIR/settings.json and each run's plan output in DIR/runs/<scenario>/<planner>/<run>/. A scenario at a\n"
    "swept clearance is named <scenario>@<clearance> in the logs, the summary and runs/.\n\n"
    "  --scenarios LIST     comma-separated built-in scenarios, or all (`unbolt scenarios` lists them)\n"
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
    "                       end on it are the same on any machine and load (must match when resuming)\n"
    "  --out DIR            output folder (created; an existing bench there is resumed)\n"
    "  --jobs J             runs at a time (default 1)\n"
    "  --shard I/N          only every N-th run of the list, starting at the I-th (1 <= I <= N), for\n"
    "                       running on N machines; `unbolt bench-merge` combines the outputs\n";

volatile sig_atomic_t gInterrupted = 0;
void onSignal(int) { gInterrupted = 1; }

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

std::string duration(double s) {
    char buf[64];
    if (!std::isfinite(s) || s < 0) return "?";
    const long t = static_cast<long>(std::lround(s));
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
    else if (t >= 60)
        std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%lds", t);
    return buf;
}

struct Child {
    pid_t pid = -1;
    RunKey key;
    std::uint32_t seed = 0;
    fs::path dir;
    std::chrono::steady_clock::time_point started;
    bool killedByWatchdog = false;
};

Child launch(const std::string& exe, const RunKey& key, const BenchScenario& source, double timeLimit, long maxChecks,
             const fs::path& outDir) {
    Child c;
    c.key = key;
    c.seed = runSeed(key);
    c.dir = outDir / "runs" / key.cell() / key.planner / std::to_string(key.run);
    fs::create_directories(c.dir);
    fs::remove(c.dir / "result.json");
    char limit[64];
    std::snprintf(limit, sizeof limit, "%.17g", timeLimit);
    std::vector<std::string> argv = {exe, "plan"};
    if (!source.assembly.empty()) {
        argv.insert(argv.end(), {isProblemFile(source.assembly) ? "--problem" : "--assembly", source.assembly.string()});
    } else {
        argv.insert(argv.end(), {"--scenario", key.scenario});
        if (key.clearance > 0.0) {
            char c17[64];
            std::snprintf(c17, sizeof c17, "%.17g", key.clearance);
            argv.insert(argv.end(), {"--clearance", c17});
        }
    }
    argv.insert(argv.end(), {"--planner", key.planner, "--time-limit", limit, "--seed", std::to_string(c.seed), "--out",
                             c.dir.string()});
    if (maxChecks > 0) argv.insert(argv.end(), {"--max-checks", std::to_string(maxChecks)});
    const std::string log = (c.dir / "plan.log").string();
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const pid_t parent = ::getpid();
    c.started = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
    if (pid == 0) {
        // Child: its own process group (a terminal's Ctrl-C reaches only the bench, which stops the runs
        // itself), killed if the bench dies, output to the run's plan.log.
        ::setpgid(0, 0);
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(127);
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            ::dup2(fd, 1);
            ::dup2(fd, 2);
            ::close(fd);
        }
        ::execv(cargv[0], cargv.data());
        ::_exit(127);
    }
    c.pid = pid;
    return c;
}

std::string lastLine(const fs::path& file) {
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    return last;
}

RunRow collect(const Child& c, int status, const rusage& usage) {
    RunRow r;
    r.key = c.key;
    r.seed = c.seed;
    r.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.started).count();
    r.maxRssKb = usage.ru_maxrss;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    r.timeS = r.wallS;
    if (WIFSIGNALED(status)) {
        r.status = c.killedByWatchdog ? "crash: killed after exceeding the time limit"
                                      : std::string("crash: ") + strsignal(WTERMSIG(status));
        return r;
    }
    if (r.exitCode == 0 || r.exitCode == 1) {
        try {
            std::ifstream in(c.dir / "result.json");
            const auto j = nlohmann::json::parse(in);
            r.solved = j.at("solved").get<bool>();
            r.status = j.at("status").get<std::string>();
            r.timeS = j.at("time_s").get<double>();
            r.iterations = j.value("iterations", 0LL);
            r.collisionChecks = j.value("collision_checks", 0LL);
            r.pathLength = j.value("raw_path_length", j.value("path_length", 0.0));
            if (j.contains("simplification") && j["simplification"].contains("time_s")) {
                r.simplificationTimeS = j["simplification"]["time_s"].get<double>();
                r.simplifiedLength = j.value("path_length", 0.0);  // the final path: simplified, or raw if kept
            }
            r.pathValid = j.contains("path_check") && j["path_check"].value("valid", false) &&
                          j["path_check"].value("ends_in_goal", false);
            return r;
        } catch (const std::exception& e) {
            r.status = std::string("crash: unreadable result.json: ") + e.what();
            r.solved = false;
            r.timeS = r.wallS;
            return r;
        }
    }
    r.status = "crash: exit " + std::to_string(r.exitCode) + ": " + lastLine(c.dir / "plan.log");
    return r;
}

}  // namespace

int runBench(const std::vector<std::string>& argv) {
    std::set<std::string> valued = {"scenarios", "clearances", "assemblies", "problems", "planners", "runs", "time-limit",
                                    "max-checks", "out", "jobs", "shard"};
    valued.insert(slurmValuedOptions().begin(), slurmValuedOptions().end());
    Args args(argv, valued, slurmFlagOptions());
    if (args.help()) {
        std::printf("%s%s", kBenchHelp, kBenchSlurmHelp);
        return 0;
    }
    std::vector<std::string> scenarioNames;
    for (const auto& s : assets::builtinScenarios()) scenarioNames.push_back(s.name);
    const auto assemblies = args.get("assemblies");
    const auto problemsDir = args.get("problems");
    if (!args.has("scenarios") && !assemblies && !problemsDir)
        throw InputError("--scenarios", "missing",
                         "give a comma-separated list of scenarios, or all, or --assemblies DIR");
    const auto scenarios =
        args.has("scenarios") ? pickList(args, "scenarios", scenarioNames, "scenarios") : std::vector<std::string>{};
    const auto clearances = parseClearances(args.get("clearances"));
    std::vector<std::string> notes;
    auto cells = problemsDir && !args.has("scenarios") && !assemblies
                     ? std::vector<BenchScenario>{}
                     : selectScenarios(scenarios, clearances, assemblies ? fs::path(*assemblies) : fs::path(), &notes);
    const ProblemBench own =
        problemsDir ? addProblemScenarios(*problemsDir, args.has("time-limit"), args.has("runs"), cells) : ProblemBench{};
    for (const auto& n : notes) std::fprintf(stderr, "bench: %s\n", n.c_str());
    if (cells.empty())
        throw InputError("--clearances", "leaves no scenario to run (every clearance is above every scenario's maximum)",
                         "give smaller clearances (`unbolt scenarios` lists each maximum)");
    const auto planners = pickList(args, "planners", plannerRegistry().names(), "planners");
    const auto [ownTimeLimits, ownRuns] = own.defaults();  // the .cfg's, where --time-limit/--runs are not given
    if (!args.has("runs") && !ownRuns) throw InputError("--runs", "missing", "give the number of runs per scenario and planner");
    const int runs = static_cast<int>(args.integer("runs", ownRuns, 1, 1000000));
    if (!args.has("time-limit") && !(ownTimeLimits > 0)) throw InputError("--time-limit", "missing", "give the seconds per run");
    const double timeLimit = args.number("time-limit", ownTimeLimits, 1e-3, 1e7);
    const long maxChecks = args.integer("max-checks", 0, 1, std::numeric_limits<long>::max());  // 0: not given
    const auto outOpt = args.get("out");
    if (!outOpt) throw InputError("--out", "missing", "name the folder for runs.csv and the logs");
    if (args.flag("slurm")) {
        if (args.has("jobs"))
            throw InputError("--jobs", "does not go with --slurm", "--cpus-per-task sets the runs at a time of each task");
        if (args.has("shard"))
            throw InputError("--shard", "does not go with --slurm", "--shards N sets the shards; each array task runs one");
        return runBenchSlurm(args,
                             BenchGrid{scenarios, planners, runs, timeLimit, maxChecks, clearances,
                                       assemblies ? fs::absolute(*assemblies).lexically_normal().string() : "", cells},
                             *outOpt);
    }
    for (const auto* options : {&slurmValuedOptions(), &slurmFlagOptions()})
        for (const auto& o : *options)
            if (args.has(o)) throw InputError("--" + o, "goes with --slurm", "add --slurm to run the bench on Slurm");
    const int jobs = static_cast<int>(args.integer("jobs", 1, 1, 1024));
    const auto [shardIndex, shardCount] = parseShard(args.get("shard"));
    const fs::path out = *outOpt;
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw InputError("--out " + out.string(), "cannot create the folder: " + ec.message());

    // One bench per folder at a time: two would run (and record) the same runs. The lock dies with the process.
    const int lockFd = ::open((out / ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lockFd < 0 || ::flock(lockFd, LOCK_EX | LOCK_NB) != 0)
        throw InputError("--out " + out.string(), "another `unbolt bench` is running on this folder",
                         "wait for it, or stop it (a stopped bench resumes with the same command)");

    // Configuration: a resumed bench must keep its time limit (runs with another limit would mix).
    const fs::path benchJson = out / "bench.json";
    nlohmann::json config;
    if (fs::exists(benchJson)) {
        try {
            std::ifstream in(benchJson);
            config = nlohmann::json::parse(in);
        } catch (const std::exception& e) {
            throw InputError(benchJson.string(), std::string("is not valid JSON: ") + e.what());
        }
        const double previous = config.value("time_limit", timeLimit);
        if (std::abs(previous - timeLimit) > 1e-9 * std::max(1.0, previous))
            throw InputError("--time-limit", "differs from the bench already in " + out.string() + " (" +
                                                 std::to_string(previous) + " s)",
                             "resume with the same --time-limit, or use another --out");
        if (config.value("max_checks", 0L) != maxChecks)
            throw InputError("--max-checks", "differs from the bench already in " + out.string() + " (" +
                                                 std::to_string(config.value("max_checks", 0L)) + ", 0: none)",
                             "resume with the same --max-checks, or use another --out");
    } else {
        config["started"] = nowIso();
        config["host"] = hostName();
    }
    config["time_limit"] = timeLimit;
    config["max_checks"] = maxChecks;
    config["runs"] = std::max(runs, config.value("runs", 0));
    std::vector<std::string> scenarioList;
    nlohmann::json cellList = nlohmann::json::array();
    for (const auto& c : cells) {
        if (std::find(scenarioList.begin(), scenarioList.end(), c.name) == scenarioList.end())
            scenarioList.push_back(c.name);
        nlohmann::json cell = {{"scenario", c.name}};
        if (c.clearance > 0.0) cell["clearance"] = c.clearance;
        if (!c.assembly.empty()) cell["assembly"] = c.assembly.string();
        own.describe(c.cell(), cell);
        cellList.push_back(cell);
    }
    config["scenarios"] = scenarioList;
    config["cells"] = cellList;
    if (!clearances.empty()) config["clearances"] = clearances;
    if (assemblies) config["assemblies"] = fs::absolute(*assemblies).lexically_normal().string();
    config["planners"] = planners;
    config["shard"] = std::to_string(shardIndex) + "/" + std::to_string(shardCount);
    writeFileAtomic(benchJson, config.dump(2) + "\n");

    Settings settings = readSettings(out / "settings.json");
    completeSettings(settings, cells, planners);
    writeSettings(out / "settings.json", settings);

    // Resume: keep every complete row, drop lines cut short by a kill, rewrite the file cleanly.
    const fs::path runsCsv = out / "runs.csv";
    std::size_t dropped = 0;
    std::vector<RunRow> rows = readRunsCsv(runsCsv, &dropped);
    writeRunsCsv(runsCsv, rows);
    std::set<RunKey> done;
    for (const auto& r : rows) done.insert(r.key);
    const auto list = own.keep(runList(cells, planners, runs, shardIndex, shardCount));  // a .cfg's run_count
    std::map<std::string, BenchScenario> sources;  // cell -> where its scene comes from
    for (const auto& c : cells) sources[c.cell()] = c;
    std::vector<RunKey> todo;
    for (const auto& k : list)
        if (!done.count(k)) todo.push_back(k);
    const std::size_t already = list.size() - todo.size();
    std::fprintf(stderr, "bench: %zu runs (%zu scenarios x %zu planners x %d runs%s), %zu already in %s%s, %zu to go, "
                 "%d at a time, %.3g s each\n",
                 list.size(), cells.size(), planners.size(), runs,
                 shardCount > 1 ? (", shard " + config["shard"].get<std::string>()).c_str() : "", already,
                 runsCsv.c_str(), dropped ? (" (" + std::to_string(dropped) + " incomplete lines dropped)").c_str() : "",
                 todo.size(), jobs, timeLimit);

    LogMeta meta{config.value("host", hostName()), config.value("started", nowIso()), timeLimit,
                 config["runs"].get<int>()};
    auto regenerate = [&]() {
        const auto all = readRunsCsv(runsCsv);
        writeOmplLogs(out, all, settings, meta);
        own.writeLogs(out, all, settings, meta);  // a .cfg's log carries its own time limit and run count
    };
    if (!rows.empty()) regenerate();  // the logs match runs.csv even if this session is killed too

    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    struct sigaction oldInt {}, oldTerm {}, oldHup {};
    sigaction(SIGINT, &sa, &oldInt);
    sigaction(SIGTERM, &sa, &oldTerm);
    sigaction(SIGHUP, &sa, &oldHup);
    gInterrupted = 0;

    const bool tty = ::isatty(2);
    const std::string exe = selfExe();
    std::map<std::string, std::pair<int, int>> success;  // planner -> solved, runs (this list)
    std::set<RunKey> inList(list.begin(), list.end());
    for (const auto& r : rows)
        if (inList.count(r.key)) {
            success[r.key.planner].second++;
            success[r.key.planner].first += r.solved;
        }
    std::vector<Child> running;
    std::size_t next = 0, finished = 0;
    double wallSum = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    auto lastDraw = t0 - std::chrono::seconds(10);

    auto progressLine = [&]() {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::size_t left = todo.size() - finished;
        double eta = finished ? elapsed / static_cast<double>(finished) * static_cast<double>(left)
                              : static_cast<double>(left) * (timeLimit + 1.0) / jobs;
        std::string rates;
        for (const auto& p : planners) {
            const auto it = success.find(p);
            if (it == success.end() || it->second.second == 0) continue;
            char b[96];
            std::snprintf(b, sizeof b, " %s %d/%d", p.c_str(), it->second.first, it->second.second);
            rates += b;
        }
        char head[160];
        std::snprintf(head, sizeof head, "[%zu/%zu] %3.0f%% elapsed %s ETA %s | solved:", already + finished,
                      list.size(), 100.0 * static_cast<double>(already + finished) / std::max<std::size_t>(1, list.size()),
                      duration(elapsed).c_str(), duration(eta).c_str());
        std::string line = std::string(head) + rates;
        // On a terminal the line is redrawn in place: it must not wrap.
        winsize ws{};
        if (tty && ::ioctl(2, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 10 && line.size() >= ws.ws_col)
            line = line.substr(0, ws.ws_col - 4) + "...";
        return line;
    };

    int exitCode = 0;
    try {
        while ((next < todo.size() || !running.empty()) && !gInterrupted) {
            while (next < todo.size() && static_cast<int>(running.size()) < jobs && !gInterrupted)
            {
                const RunKey& key = todo[next++];
                running.push_back(launch(exe, key, sources.at(key.cell()), own.timeLimit(key.cell(), timeLimit),
                                         maxChecks, out));
            }
            int status = 0;
            rusage usage{};
            const pid_t pid = ::wait4(-1, &status, WNOHANG, &usage);
            if (pid > 0) {
                auto it = std::find_if(running.begin(), running.end(), [&](const Child& c) { return c.pid == pid; });
                if (it == running.end()) continue;
                const Child c = *it;
                running.erase(it);
                // A run stopped by the interruption is not a result: it runs again on resume.
                if (gInterrupted && !WIFEXITED(status)) break;
                const RunRow row = collect(c, status, usage);
                appendLineDurable(runsCsv, toCsvLine(row));
                ++finished;
                wallSum += row.wallS;
                success[row.key.planner].second++;
                success[row.key.planner].first += row.solved;
                char line[512];
                std::snprintf(line, sizeof line, "%-14s %-14s run %-3d %-10s %8.3f s  %s", row.key.cell().c_str(),
                              row.key.planner.c_str(), row.key.run, row.solved ? "solved" : "not solved", row.timeS,
                              row.status.c_str());
                if (tty)
                    std::fprintf(stderr, "\r\033[K%s\n%s", line, progressLine().c_str());
                else
                    std::fprintf(stderr, "%s  %s\n", progressLine().c_str(), line);
                lastDraw = std::chrono::steady_clock::now();
                continue;
            }
            // Watchdog: a run that overstays its limit by far is a crash, not a hang of the bench.
            const auto now = std::chrono::steady_clock::now();
            for (auto& c : running)
                if (!c.killedByWatchdog &&
                    std::chrono::duration<double>(now - c.started).count() > runWallBound(timeLimit)) {
                    c.killedByWatchdog = true;
                    ::kill(c.pid, SIGKILL);
                }
            if (tty && now - lastDraw > std::chrono::milliseconds(1000)) {
                std::fprintf(stderr, "\r\033[K%s", progressLine().c_str());
                lastDraw = now;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    } catch (...) {
        for (const auto& c : running) ::kill(c.pid, SIGKILL);
        for (const auto& c : running) ::waitpid(c.pid, nullptr, 0);
        throw;
    }
    if (gInterrupted) {
        for (const auto& c : running) ::kill(c.pid, SIGTERM);
        for (const auto& c : running) {
            for (int i = 0; i < 50 && ::waitpid(c.pid, nullptr, WNOHANG) == 0; ++i)
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            ::kill(c.pid, SIGKILL);
            ::waitpid(c.pid, nullptr, 0);
        }
        exitCode = 130;
    }
    sigaction(SIGINT, &oldInt, nullptr);
    sigaction(SIGTERM, &oldTerm, nullptr);
    sigaction(SIGHUP, &oldHup, nullptr);
    if (tty) std::fprintf(stderr, "\r\033[K%s\n", progressLine().c_str());

    regenerate();
    const auto all = readRunsCsv(runsCsv);
    std::vector<RunRow> mine;
    for (const auto& r : all)
        if (inList.count(r.key)) mine.push_back(r);
    if (exitCode == 130) {
        std::fprintf(stderr, "bench: interrupted with %zu of %zu runs done; run the same command to resume\n",
                     mine.size(), list.size());
        return exitCode;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s", summaryTable(mine).c_str());
    std::printf("bench        %zu runs done (%zu this time) in %.1f s wall, %.1f s of run time, %d at a time\n",
                mine.size(), finished, elapsed, wallSum, jobs);
    for (const auto& [cell, why] : loadFailures(settings))
        if (sources.count(cell)) std::printf("not loaded   %s: %s\n", cell.c_str(), why.c_str());
    std::printf("wrote        %s, %s/<scenario>.log (%zu)\n", runsCsv.c_str(), out.c_str(), cells.size());
    return 0;
}

}  // namespace unbolt::cli
