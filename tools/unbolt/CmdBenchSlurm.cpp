// unbolt bench --slurm: the bench grid as one Slurm job array, array task I running
// `unbolt bench --shard I/N --out OUT/shards/I`, and a dependent job that merges the shards into OUT and draws
// the success-rate plot. Re-running the same command submits only the shards whose runs.csv is incomplete
// (the resume of `bench`, at shard level), and a new merge job.
//
// OUT/slurm/ holds sweep.json (the grid; a resubmission must match it), shard.sbatch and merge.sbatch (written
// atomically at each submission), jobs.csv (one line per submission) and logs/ (the jobs' output).
#include <fcntl.h>
#include <poll.h>
#include <pwd.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "tools/unbolt/BenchData.h"
#include "tools/unbolt/BenchSlurm.h"
#include "tools/unbolt/Commands.h"

#ifndef UNBOLT_PLOTS_DIR
#define UNBOLT_PLOTS_DIR ""
#endif

namespace unbolt::cli {

namespace fs = std::filesystem;
using namespace bench;

namespace {

// Default shard size. The paper's 8 x 7 x 10 = 560 runs make 70 shards; with 2 runs at a time a shard is four
// rounds of at most one run's watchdog bound each (19 min with 100 s runs): short enough to backfill, long
// enough that queueing and start-up do not dominate.
constexpr int kRunsPerShard = 8;
constexpr int kDefaultCpus = 2;
constexpr long kTaskStartupS = 300;        // queue-to-start slack of a task: node start-up, shared filesystems
constexpr const char* kMergeTime = "00:30:00";  // merging and plotting take seconds; generous for slow filesystems

}  // namespace

const char* kBenchSlurmHelp =
    "\nOn a Slurm cluster (OUT and the unbolt build on a filesystem the compute nodes see):\n"
    "  --slurm              write OUT/slurm/shard.sbatch and merge.sbatch and submit them: one job array,\n"
    "                       task I running `unbolt bench --shard I/N --out OUT/shards/I`, then a merge job\n"
    "                       (afterany) that runs `--merge` into OUT (runs.csv, logs) and draws\n"
    "                       OUT/success.png (tools/plots/success_rate.py; a failed plot keeps the logs).\n"
    "                       Running the same command again submits only the shards whose runs.csv lacks\n"
    "                       runs, and a new merge job; a different grid in the same OUT is an error.\n"
    "  --shards N           array tasks (default: one per 8 runs of the grid, rounded up; the paper's\n"
    "                       8 x 7 x 10 = 560 runs make 70 shards of 8 runs)\n"
    "  --cpus-per-task C    CPUs of each task = its runs at a time (default 2; every run is one process)\n"
    "  --slurm-time T       time limit of each task, in Slurm's format ([D-]HH:MM:SS, MM, ...). Default:\n"
    "                       the longest a shard can take, every run at the bench's watchdog bound\n"
    "                       (1.5 x --time-limit + 60 s) C at a time, plus 5 min (the paper's: 00:19:00);\n"
    "                       may change between submissions, e.g. more time for shards that timed out\n"
    "  --partition P        partition of both jobs (default: the cluster's default partition)\n"
    "  --sbatch-args=\"A B\"\n"
    "                       more sbatch options for both jobs, given with = (they start with --), e.g.\n"
    "                       --sbatch-args=\"--account=lab --qos=short\"\n"
    "  --merge              merge OUT/shards/* into OUT here and now (what the merge job runs); exits 1,\n"
    "                       naming the incomplete shards, without writing anything when one lacks runs\n"
    "  --dry-run            write the scripts and print the sbatch commands; submit nothing\n";

const std::set<std::string>& slurmValuedOptions() {
    static const std::set<std::string> s = {"shards", "cpus-per-task", "slurm-time", "partition", "sbatch-args"};
    return s;
}

const std::set<std::string>& slurmFlagOptions() {
    static const std::set<std::string> s = {"slurm", "merge", "dry-run"};
    return s;
}

namespace {

std::string join(const std::vector<std::string>& v, const std::string& sep) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
    return out;
}

std::string shQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

/// The shortest decimal that reads back as exactly v (0.3, not 0.29999999999999999).
std::string exact(double v) {
    char buf[64];
    for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

/// Slurm's --array syntax for sorted indices: 1-3,5,7-8.
std::string arraySpec(const std::vector<int>& indices) {
    std::string out;
    for (std::size_t i = 0; i < indices.size();) {
        std::size_t j = i;
        while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
        out += (out.empty() ? "" : ",") + std::to_string(indices[i]);
        if (j > i) out += "-" + std::to_string(indices[j]);
        i = j + 1;
    }
    return out;
}

/// Seconds as Slurm's [D-]HH:MM:SS.
std::string slurmDuration(long s) {
    char buf[48];
    if (s >= 86400)
        std::snprintf(buf, sizeof buf, "%ld-%02ld:%02ld:%02ld", s / 86400, (s / 3600) % 24, (s / 60) % 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}

std::string findOnPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::istringstream in(path ? path : "");
    std::string dir;
    while (std::getline(in, dir, ':')) {
        if (dir.empty()) continue;
        const fs::path p = fs::path(dir) / name;
        std::error_code ec;
        if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) return p.string();
    }
    return {};
}

struct ProcessResult {
    int code = -1;
    std::string out, err;
};

/// Runs argv[0] (a path) with these arguments, returns its exit code and what it wrote to stdout and stderr.
ProcessResult runProcess(const std::vector<std::string>& argv) {
    int outPipe[2], errPipe[2];
    if (::pipe2(outPipe, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    if (::pipe2(errPipe, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    std::vector<std::string> copy = argv;
    std::vector<char*> cargv;
    for (auto& a : copy) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        ::dup2(outPipe[1], 1);
        ::dup2(errPipe[1], 2);
        ::execv(cargv[0], cargv.data());
        std::fprintf(stderr, "cannot run %s: %s\n", cargv[0], std::strerror(errno));
        ::_exit(127);
    }
    ::close(outPipe[1]);
    ::close(errPipe[1]);
    ProcessResult r;
    pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
    std::string* sinks[2] = {&r.out, &r.err};
    for (int open = 2; open > 0;) {
        if (::poll(fds, 2, -1) < 0 && errno != EINTR) break;
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            char buf[4096];
            const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
            if (n > 0) {
                sinks[i]->append(buf, static_cast<std::size_t>(n));
            } else if (n == 0 || errno != EINTR) {
                ::close(fds[i].fd);
                fds[i].fd = -1;
                --open;
            }
        }
    }
    for (const auto& f : fds)
        if (f.fd >= 0) ::close(f.fd);
    int status = 0;
    ::waitpid(pid, &status, 0);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    return r;
}

std::string oneLine(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    std::replace(s.begin(), s.end(), '\n', ' ');
    return s;
}

bool isDigits(const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// Slurm's time formats: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S.
bool isSlurmTime(std::string t) {
    const auto dash = t.find('-');
    if (dash != std::string::npos) {
        if (!isDigits(t.substr(0, dash))) return false;
        t = t.substr(dash + 1);
    }
    std::vector<std::string> parts;
    std::istringstream in(t);
    for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
    if (!t.empty() && t.back() == ':') return false;
    return !parts.empty() && parts.size() <= 3 && std::all_of(parts.begin(), parts.end(), isDigits);
}

struct SlurmOptions {
    int shards = 1;
    int cpus = kDefaultCpus;
    std::string time;
    std::optional<std::string> partition;
    std::vector<std::string> sbatchArgs;
    bool merge = false, dryRun = false;
};

SlurmOptions parseOptions(const Args& args, const BenchGrid& grid) {
    SlurmOptions o;
    const long total = static_cast<long>(grid.cells.size() * grid.planners.size()) * grid.runs;
    o.shards = static_cast<int>(args.integer("shards", (total + kRunsPerShard - 1) / kRunsPerShard, 1, total));
    o.cpus = static_cast<int>(args.integer("cpus-per-task", kDefaultCpus, 1, 1024));
    if (const auto t = args.get("slurm-time")) {
        if (!isSlurmTime(*t))
            throw InputError("--slurm-time", "expects Slurm's time format, got \"" + *t + "\"",
                             "e.g. 02:00:00, 90 (minutes) or 1-00:00:00");
        o.time = *t;
    } else {
        const long perShard = (total + o.shards - 1) / o.shards;
        const long rounds = (perShard + o.cpus - 1) / o.cpus;
        const double seconds = static_cast<double>(rounds) * runWallBound(grid.timeLimit) + kTaskStartupS;
        o.time = slurmDuration(60 * static_cast<long>(std::ceil(seconds / 60.0)));
    }
    o.partition = args.get("partition");
    if (o.partition && o.partition->find_first_of(" \t'\"\n") != std::string::npos)
        throw InputError("--partition " + *o.partition, "is not a partition name", "see `sinfo` for the partitions");
    std::istringstream in(args.get("sbatch-args", ""));
    for (std::string a; in >> a;) {
        if (a.rfind("-", 0) != 0)
            throw InputError("--sbatch-args " + a, "is not an sbatch option", "give options like --sbatch-args=\"--account=lab\"");
        o.sbatchArgs.push_back(a);
    }
    o.merge = args.flag("merge");
    o.dryRun = args.flag("dry-run");
    return o;
}

fs::path shardDir(const fs::path& out, int i) { return out / "shards" / std::to_string(i); }

struct ShardState {
    int index = 0;
    std::size_t expected = 0, done = 0;
    bool complete() const { return done == expected; }
};

/// How many of the runs each shard should hold are in its runs.csv (the shard's run list, without running it).
std::vector<ShardState> shardStates(const BenchGrid& g, int shards, const fs::path& out) {
    std::vector<ShardState> states;
    for (int i = 1; i <= shards; ++i) {
        ShardState s;
        s.index = i;
        std::set<RunKey> have;
        for (const auto& r : readRunsCsv(shardDir(out, i) / "runs.csv")) have.insert(r.key);
        for (const auto& k : g.problems.keep(runList(g.cells, g.planners, g.runs, i, shards))) {
            ++s.expected;
            s.done += have.count(k);
        }
        states.push_back(s);
    }
    return states;
}

std::string describeIncomplete(const std::vector<ShardState>& incomplete) {
    std::string out;
    std::size_t listed = 0;
    for (const auto& s : incomplete) {
        if (++listed > 12) {
            out += ", ...";
            break;
        }
        out += (out.empty() ? "" : ", ") + std::to_string(s.index) + " (" + std::to_string(s.done) + "/" +
               std::to_string(s.expected) + " runs)";
    }
    return out;
}

/// The grid of a sweep folder: written at the first submission, a later one must give the same.
void checkSweep(const fs::path& file, const nlohmann::json& now, const fs::path& out) {
    if (!fs::exists(file)) return;
    nlohmann::json before;
    try {
        std::ifstream in(file);
        before = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw InputError(file.string(), std::string("is not valid JSON: ") + e.what(),
                         "restore it, or use another --out");
    }
    const std::pair<const char*, const char*> fields[] = {{"scenarios", "--scenarios"}, {"planners", "--planners"},
                                                          {"runs", "--runs"},           {"time_limit", "--time-limit"},
                                                          {"max_checks", "--max-checks"}, {"shards", "--shards"},
                                                          {"clearances", "--clearances"}, {"assemblies", "--assemblies"},
                                                          {"problems", "--problems"}, {"params", "--param"}};
    for (const auto& [key, option] : fields)
        if (before.value(key, nlohmann::json()) != now.value(key, nlohmann::json()))
            throw InputError(option, "differs from the sweep already in " + out.string() + " (" +
                                         before.value(key, nlohmann::json()).dump() + ")",
                             "give the same grid to resume it, or use another --out");
}

/// " --param NAME=VALUE" for each parameter, shell-quoted.
std::string paramArgs(const PlannerParams& params) {
    std::string out;
    for (const auto& [name, value] : params) out += " --param " + shQuote(name + "=" + value);
    return out;
}

std::string gridArgs(const BenchGrid& g) {
    std::vector<std::string> clearances;
    for (double c : g.clearances) clearances.push_back(exact(c));
    return (g.scenarios.empty() ? std::string() : "--scenarios " + shQuote(join(g.scenarios, ",")) + " ") +
           (clearances.empty() ? std::string() : "--clearances " + join(clearances, ",") + " ") +
           (g.assemblies.empty() ? std::string() : "--assemblies " + shQuote(g.assemblies) + " ") +
           g.problems.benchArgs(shQuote, g.runs, exact(g.timeLimit)) + "--planners " + shQuote(join(g.planners, ",")) +
           (g.maxChecks > 0 ? " --max-checks " + std::to_string(g.maxChecks) : std::string()) + paramArgs(g.params);
}

std::string sbatchHeader(const std::string& name, const fs::path& log, int cpus, const std::string& time,
                         const SlurmOptions& o) {
    std::string h = "#SBATCH --job-name=" + name + "\n#SBATCH --output=" + log.string() +
                    "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" + std::to_string(cpus) +
                    "\n#SBATCH --time=" + time + "\n";
    if (o.partition) h += "#SBATCH --partition=" + *o.partition + "\n";
    return h;
}

std::string shardScript(const BenchGrid& g, const SlurmOptions& o, const fs::path& out, const std::string& exe) {
    const std::string n = std::to_string(o.shards);
    return "#!/bin/bash\n"
           "# Written by `unbolt bench --slurm` for the sweep in " + out.string() + ":\n"
           "# array task I runs shard I/" + n + " of the grid into shards/I (resumes what that shard holds).\n"
           "# By hand: sbatch --array=3,7 " + (out / "slurm" / "shard.sbatch").string() + "\n" +
           sbatchHeader("unbolt-bench", out / "slurm" / "logs" / "shard-%A_%a.out", o.cpus, o.time, o) +
           "set -euo pipefail\n"
           "shard=\"${SLURM_ARRAY_TASK_ID:?submit this with sbatch --array=1-" + n + "}\"\n"
           "exec " + shQuote(exe) + " bench " + gridArgs(g) + " --jobs " + std::to_string(o.cpus) +
           " --shard \"$shard/" + n + "\" --out " + shQuote((out / "shards").string() + "/") + "\"$shard\"\n";
}

// The plot scripts: installed next to the executable (<prefix>/bin/unbolt -> <prefix>/share/unbolt/plots), else
// the source tree's tools/plots that this build was configured from.
std::string plotsDir(const std::string& exe) {
    const fs::path installed = fs::path(exe).parent_path().parent_path() / "share" / "unbolt" / "plots";
    std::error_code ec;
    if (fs::is_directory(installed, ec)) return installed.string();
    return UNBOLT_PLOTS_DIR;
}

std::string mergeScript(const BenchGrid& g, const SlurmOptions& o, const fs::path& out, const std::string& exe) {
    const std::string dir = plotsDir(exe);
    const std::string plot = dir.empty() ? "" : dir + "/success_rate.py";
    const std::string q = shQuote(out.string());
    return "#!/bin/bash\n"
           "# Written by `unbolt bench --slurm` for the sweep in " + out.string() + ":\n"
           "# after the array (afterany, so it runs even when a shard failed): merges the shards into runs.csv\n"
           "# and the OMPL logs, or fails naming the incomplete shards; then draws success.png.\n" +
           sbatchHeader("unbolt-bench-merge", out / "slurm" / "logs" / "merge-%j.out", 1, kMergeTime, o) +
           "set -uo pipefail\n" + shQuote(exe) + " bench " + gridArgs(g) + " --shards " + std::to_string(o.shards) +
           " --out " + q + " --slurm --merge || exit $?\n"
           "plot=" + shQuote(plot) + "\n"
           "if [ -f \"$plot\" ]; then\n"
           "    /usr/bin/python3 \"$plot\" " + q + " --out " + shQuote((out / "success.png").string()) +
           " || echo \"unbolt bench: the success-rate plot failed (exit $?); the merged runs.csv and logs in " +
           out.string() + " are complete\" >&2\n"
           "else\n"
           "    echo \"unbolt bench: no plot: $plot not found\" >&2\n"
           "fi\n";
}

/// Submits a script; returns the job id sbatch --parsable prints ("123" or "123;cluster").
std::string submit(const std::string& sbatch, std::vector<std::string> options, const fs::path& script,
                   const SlurmOptions& o) {
    std::vector<std::string> argv = {sbatch, "--parsable"};
    argv.insert(argv.end(), options.begin(), options.end());
    argv.insert(argv.end(), o.sbatchArgs.begin(), o.sbatchArgs.end());
    argv.push_back(script.string());
    const ProcessResult r = runProcess(argv);
    const std::string id = r.out.substr(0, r.out.find_first_not_of("0123456789"));
    if (r.code != 0 || id.empty())
        throw InputError("sbatch " + script.filename().string(),
                         "failed (exit " + std::to_string(r.code) + "): " + oneLine(r.err + r.out),
                         "check --partition, --slurm-time, --cpus-per-task and --sbatch-args against `sinfo`");
    return id;
}

/// Lines of `squeue -r` (job or array task ids) that belong to earlier submissions of this sweep.
std::vector<std::string> stillQueued(const fs::path& jobsCsv, const std::string& sbatch) {
    std::set<std::string> ids;
    std::ifstream in(jobsCsv);
    for (std::string line; std::getline(in, line);) {
        std::istringstream f(line);
        std::string when, array, shards, merge;
        std::getline(f, when, ',');
        std::getline(f, array, ',');
        std::getline(f, shards, ',');
        std::getline(f, merge, ',');
        for (const auto& id : {array, merge})
            if (!id.empty() && std::isdigit(static_cast<unsigned char>(id[0]))) ids.insert(id);
    }
    if (ids.empty()) return {};
    const fs::path squeue = fs::path(sbatch).parent_path() / "squeue";
    const passwd* pw = ::getpwuid(::getuid());
    const ProcessResult r = runProcess({squeue.string(), "-h", "-r", "-o", "%i", "-u", pw ? pw->pw_name : "root"});
    if (r.code != 0) {
        std::fprintf(stderr, "bench: warning: could not check the queue for this sweep's jobs (%s: %s)\n",
                     squeue.c_str(), oneLine(r.err).c_str());
        return {};
    }
    std::vector<std::string> queued;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
        if (ids.count(line.substr(0, line.find('_')))) queued.push_back(line);
    return queued;
}

int mergeShards(const std::vector<ShardState>& states, const fs::path& out) {
    std::vector<ShardState> incomplete;
    std::vector<std::string> from;
    for (const auto& s : states) {
        if (!s.complete()) incomplete.push_back(s);
        from.push_back(shardDir(out, s.index).string());
    }
    if (!incomplete.empty()) {
        std::fprintf(stderr,
                     "bench --merge: %zu of %zu shards incomplete: %s; nothing merged into %s. Run the same "
                     "`unbolt bench ... --slurm` command to resubmit only these shards\n",
                     incomplete.size(), states.size(), describeIncomplete(incomplete).c_str(), out.c_str());
        return 1;
    }
    return runBenchMerge({"--from", join(from, ","), "--out", out.string()});
}

/// What --dry-run prints instead of submitting.
void printDryRun(const std::string& sbatch, const SlurmOptions& o, const fs::path& slurmDir,
                 const std::vector<int>& missing) {
    const fs::path shardSbatch = slurmDir / "shard.sbatch", mergeSbatch = slurmDir / "merge.sbatch";
    std::printf("dry run      wrote %s and %s; would submit:\n", shardSbatch.c_str(), mergeSbatch.c_str());
    if (!missing.empty())
        std::printf("             %s --parsable --array=%s %s%s\n", sbatch.c_str(), arraySpec(missing).c_str(),
                    join(o.sbatchArgs, " ").append(o.sbatchArgs.empty() ? "" : " ").c_str(), shardSbatch.c_str());
    std::printf("             %s --parsable%s %s%s\n", sbatch.c_str(),
                missing.empty() ? "" : " --dependency=afterany:<array job>",
                join(o.sbatchArgs, " ").append(o.sbatchArgs.empty() ? "" : " ").c_str(), mergeSbatch.c_str());
}

/// Submits the array job of the `missing` shards (if any) and the merge job after it; records both in jobs.csv.
void submitSweep(const std::string& sbatch, const SlurmOptions& o, const fs::path& out,
                 const std::vector<int>& missing) {
    const fs::path slurmDir = out / "slurm";
    const fs::path shardSbatch = slurmDir / "shard.sbatch", mergeSbatch = slurmDir / "merge.sbatch";
    const std::string array = arraySpec(missing);
    std::string arrayJob = "-";
    std::vector<std::string> mergeDeps;
    if (!missing.empty()) {
        arrayJob = submit(sbatch, {"--array=" + array}, shardSbatch, o);
        mergeDeps.push_back("--dependency=afterany:" + arrayJob);
        std::printf("submitted    array job %s: shards %s (%zu task%s, %d CPU%s and --time %s each)\n",
                    arrayJob.c_str(), array.c_str(), missing.size(), missing.size() == 1 ? "" : "s", o.cpus,
                    o.cpus == 1 ? "" : "s", o.time.c_str());
    }
    // jobs.csv: what was submitted (the queue check of the next submission reads it).
    const fs::path jobsCsv = slurmDir / "jobs.csv";
    if (!fs::exists(jobsCsv)) appendLineDurable(jobsCsv, "submitted,array_job,shards,merge_job");
    const std::string record = nowIso() + "," + arrayJob + "," + (array.empty() ? "-" : array) + ",";
    std::string mergeJob;
    try {
        mergeJob = submit(sbatch, mergeDeps, mergeSbatch, o);
    } catch (const InputError& e) {
        if (arrayJob == "-") throw;
        appendLineDurable(jobsCsv, record + "-");
        throw InputError("sbatch merge.sbatch", std::string(e.what()) + " (array job " + arrayJob + " was submitted)",
                         "run the same command again once it is over: it submits the merge");
    }
    appendLineDurable(jobsCsv, record + mergeJob);
    std::printf("submitted    merge job %s%s: merges into %s, then draws success.png\n", mergeJob.c_str(),
                arrayJob == "-" ? "" : (" after job " + arrayJob).c_str(), out.c_str());
    std::printf("logs         %s (watch: squeue -j %s%s)\n", (slurmDir / "logs").c_str(),
                arrayJob == "-" ? "" : (arrayJob + ",").c_str(), mergeJob.c_str());
}

}  // namespace

int runBenchSlurm(const Args& args, const BenchGrid& grid, const fs::path& outArg) {
    const SlurmOptions o = parseOptions(args, grid);
    if (!grid.params.empty()) {  // every shard would refuse them: say so before submitting
        bench::Settings probe;
        completeSettings(probe, {grid.cells.front()}, grid.planners, grid.params);
    }
    std::error_code ec;
    const fs::path out = fs::absolute(outArg, ec).lexically_normal();
    // The path goes into #SBATCH lines and a comma-separated --from list, which hold no such characters.
    if (out.string().find_first_of(" \t\n,'\"") != std::string::npos)
        throw InputError("--out " + outArg.string(), "holds a space, comma or quote, which Slurm's #SBATCH lines "
                         "cannot carry", "use a folder path without them");
    const fs::path slurmDir = out / "slurm";
    fs::create_directories(slurmDir / "logs", ec);
    if (ec) throw InputError("--out " + out.string(), "cannot create the folder: " + ec.message());

    // One submission or merge of a sweep at a time (two would submit the same shards twice).
    const int lockFd = ::open((slurmDir / ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lockFd < 0 || ::flock(lockFd, LOCK_EX | LOCK_NB) != 0)
        throw InputError("--out " + out.string(), "another `unbolt bench --slurm` is submitting or merging this sweep",
                         "wait for it to finish");

    nlohmann::json sweep = {{"scenarios", grid.scenarios}, {"planners", grid.planners}, {"runs", grid.runs},
                            {"time_limit", grid.timeLimit}, {"max_checks", grid.maxChecks}, {"shards", o.shards}};
    if (!grid.clearances.empty()) sweep["clearances"] = grid.clearances;
    if (!grid.assemblies.empty()) sweep["assemblies"] = grid.assemblies;
    if (!grid.problems.folder.empty()) sweep["problems"] = grid.problems.folder.string();
    if (!grid.params.empty()) sweep["params"] = grid.params;
    const fs::path sweepJson = slurmDir / "sweep.json";
    checkSweep(sweepJson, sweep, out);
    const auto states = shardStates(grid, o.shards, out);
    if (o.merge) {
        const int merged = mergeShards(states, out);
        if (merged == 0) grid.problems.rewriteMergedLogs(out);  // a .cfg's log: its own time limit and run count
        return merged;
    }

    std::vector<int> missing;
    std::vector<ShardState> incomplete;
    std::size_t maxRuns = 0;
    for (const auto& s : states) {
        maxRuns = std::max(maxRuns, s.expected);
        if (!s.complete()) {
            missing.push_back(s.index);
            incomplete.push_back(s);
        }
    }
    const std::size_t total = grid.cells.size() * grid.planners.size() * static_cast<std::size_t>(grid.runs);
    std::printf("sweep        %zu runs (%zu scenarios x %zu planners x %d runs, %s s each) in %d shards of up to %zu "
                "runs, %s\n",
                total, grid.cells.size(), grid.planners.size(), grid.runs, exact(grid.timeLimit).c_str(),
                o.shards, maxRuns, out.c_str());
    const bool noneStarted = std::all_of(states.begin(), states.end(), [](const ShardState& s) { return !s.done; });
    if (missing.empty())
        std::printf("shards       all %d complete: only the merge is submitted\n", o.shards);
    else if (noneStarted)
        std::printf("shards       all %d to run (none started)\n", o.shards);
    else
        std::printf("shards       %zu of %d to run: %s\n", missing.size(), o.shards,
                    describeIncomplete(incomplete).c_str());

    std::string sbatch = findOnPath("sbatch");
    if (sbatch.empty() && !o.dryRun)
        throw InputError("sbatch", "Slurm's sbatch not found on PATH",
                         "install slurm-client or run on a login node (--dry-run writes the scripts without it)");
    if (!o.dryRun) {
        const auto queued = stillQueued(slurmDir / "jobs.csv", sbatch);
        if (!queued.empty())
            throw InputError("--out " + out.string(),
                             std::to_string(queued.size()) + " jobs of this sweep are still queued or running (" +
                                 join(std::vector<std::string>(queued.begin(), queued.begin() + std::min<std::size_t>(
                                                                                   queued.size(), 8)), " ") +
                                 (queued.size() > 8 ? " ..." : "") + ")",
                             "wait for them (squeue) or cancel them (scancel), then run this again");
    }

    const std::string exe = selfExe();
    const fs::path shardSbatch = slurmDir / "shard.sbatch", mergeSbatch = slurmDir / "merge.sbatch";
    writeFileAtomic(shardSbatch, shardScript(grid, o, out, exe));
    writeFileAtomic(mergeSbatch, mergeScript(grid, o, out, exe));
    if (o.dryRun) {
        printDryRun(sbatch.empty() ? "sbatch" : sbatch, o, slurmDir, missing);
        return 0;
    }
    writeFileAtomic(sweepJson, sweep.dump(2) + "\n");
    submitSweep(sbatch, o, out, missing);
    return 0;
}

}  // namespace unbolt::cli
