// `unbolt bench --sequence LIST`: whole disassemblies benchmarked, one row per (assembly, sequence planner, part
// planner, run), each run an `unbolt disassemble` child process; rows appended durably to DIR/sequences.csv
// (resumed as runs.csv is), OMPL benchmark logs DIR/<assembly>.sequence.log regenerated from them.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <ompl/config.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "assets/Assemblies.h"
#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "registry/PlannerRegistry.h"
#include "sequence/SequencePlanner.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/BenchData.h"
#include "tools/unbolt/Commands.h"

namespace unbolt::cli {

namespace fs = std::filesystem;

namespace {

const char* kHelp =
    "usage: unbolt bench --sequence LIST --assemblies DIR|NAMES --planners LIST --runs N --time-limit S --out DIR\n"
    "                    [--slice S] [--sequence-jobs J] [--shard I/N]\n\n"
    "Benchmarks whole disassemblies: every assembly x sequence planner x part planner x run is one `unbolt\n"
    "disassemble` child process (seed from the four, so shards give the same runs). Every finished run is appended\n"
    "durably to DIR/sequences.csv (success, total time, steps, tries, rounds, collision checks; the last column holds\n"
    "the word end); the same command again resumes without losing or repeating a run. Writes\n"
    "DIR/<assembly>.sequence.log, OMPL benchmark logs whose planners are SEQUENCE+PLANNER\n"
    "(`ompl_benchmark_statistics DIR/*.log -d bench.db`), and each run's output in DIR/runs/.\n\n"
    "  --sequence LIST      comma-separated sequence planners (batch, random, queue, prog-queue), or all\n"
    "  --assemblies DIR|NAMES  every subfolder of DIR holding a multi-part assembly (0.obj, 1.obj, ...), or\n"
    "                       comma-separated built-in assemblies (`unbolt disassemble --list`; stack-N, tower-N)\n"
    "  --planners LIST      comma-separated part planners (`unbolt scenarios --planners`)\n"
    "  --runs N             runs per assembly and planner pair\n"
    "  --time-limit S       seconds for each whole sequence (must match when resuming)\n"
    "  --slice S            seconds of a part's first try (disassemble --slice; default 0.5; must match)\n"
    "  --sequence-jobs J    worker processes of each run (disassemble --jobs; default 1; must match)\n"
    "  --shard I/N          only every N-th run of the list, starting at the I-th\n"
    "  --out DIR            output folder (created; an existing one is resumed)\n";

const char* kHeader =
    "assembly,sequence,planner,run,seed,success,status,time_s,steps,tries,rounds,collision_checks,exit_code,"
    "max_rss_kb,wall_s,end";

struct Key {
    std::string assembly, sequence, planner;
    int run = 0;
    std::string pair() const { return sequence + "+" + planner; }
    bool operator<(const Key& o) const {
        return std::tie(assembly, sequence, planner, run) < std::tie(o.assembly, o.sequence, o.planner, o.run);
    }
};

struct Row {
    Key key;
    std::uint32_t seed = 0;
    bool success = false;
    std::string status;
    double timeS = 0, wallS = 0;
    long long steps = 0, tries = 0, rounds = 0, checks = 0, rssKb = 0;
    int exitCode = 0;
};

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, sep)) out.push_back(item);
    if (!s.empty() && s.back() == sep) out.emplace_back();
    return out;
}

std::string csvLine(const Row& r) {
    std::string status = r.status;
    std::replace(status.begin(), status.end(), ',', ';');
    std::replace(status.begin(), status.end(), '\n', ' ');
    char nums[256];
    std::snprintf(nums, sizeof nums, "%.9g,%lld,%lld,%lld,%lld,%d,%lld,%.9g", r.timeS, r.steps, r.tries, r.rounds,
                  r.checks, r.exitCode, r.rssKb, r.wallS);
    return r.key.assembly + "," + r.key.sequence + "," + r.key.planner + "," + std::to_string(r.key.run) + "," +
           std::to_string(r.seed) + "," + (r.success ? "1" : "0") + "," + status + "," + nums + ",end";
}

std::optional<Row> parseLine(const std::string& line) {
    const std::vector<std::string> f = split(line, ',');
    if (f.size() != 16 || f[15] != "end") return std::nullopt;
    try {
        Row r;
        r.key = {f[0], f[1], f[2], std::stoi(f[3])};
        r.seed = static_cast<std::uint32_t>(std::stoul(f[4]));
        r.success = f[5] == "1";
        r.status = f[6];
        r.timeS = std::stod(f[7]);
        long long* counts[] = {&r.steps, &r.tries, &r.rounds, &r.checks};  // columns 8..11
        for (std::size_t i = 0; i < std::size(counts); ++i) *counts[i] = std::stoll(f[8 + i]);
        r.exitCode = std::stoi(f[12]);
        r.rssKb = std::stoll(f[13]);
        r.wallS = std::stod(f[14]);
        return r;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

/// The valid rows of sequences.csv (the first of a key), rewritten without the lines a kill cut short.
std::vector<Row> resumeRows(const fs::path& file) {
    std::vector<Row> rows;
    std::ifstream in(file);
    std::string line;
    std::map<Key, bool> seen;
    while (std::getline(in, line))
        if (auto r = parseLine(line); r && !seen[r->key]) {
            seen[r->key] = true;
            rows.push_back(*r);
        }
    std::string text = std::string(kHeader) + "\n";
    for (const Row& r : rows) text += csvLine(r) + "\n";
    writeFileAtomic(file, text);
    return rows;
}

void appendDurably(const fs::path& file, const Row& r) {
    const std::string line = csvLine(r) + "\n";
    const int fd = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
    if (fd < 0 || ::write(fd, line.data(), line.size()) != static_cast<ssize_t>(line.size()) || ::fsync(fd) != 0)
        throw std::runtime_error("cannot append to " + file.string());
    ::close(fd);
}

/// One run: `unbolt disassemble` as a child process, its sequence.json read into a row.
Row runOne(const Key& key, const fs::path& source, bool builtin, const nlohmann::json& config, const fs::path& dir) {
    Row r;
    r.key = key;
    r.seed = bench::runSeed({key.assembly, key.pair(), key.run, 0.0});
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::vector<std::string> argv = {bench::selfExe(), "disassemble", builtin ? "--builtin" : "--assembly",
                                     builtin ? key.assembly : source.string(), "--sequence", key.sequence, "--planner",
                                     key.planner, "--time-limit", config["time_limit"].dump(), "--slice",
                                     config["slice"].dump(), "--jobs", config["sequence_jobs"].dump(), "--seed",
                                     std::to_string(r.seed), "--out", dir.string()};
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    const auto t0 = std::chrono::steady_clock::now();
    std::fflush(stdout);
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        const int log = ::open((dir / "disassemble.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (log >= 0) {
            ::dup2(log, 1);
            ::dup2(log, 2);
        }
        ::execv(cargv[0], cargv.data());
        std::_Exit(127);
    }
    int status = 0;
    struct rusage usage {};
    ::wait4(pid, &status, 0, &usage);
    r.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.rssKb = usage.ru_maxrss;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    try {
        std::ifstream in(dir / "sequence.json");
        if (!in) throw std::runtime_error("no sequence.json (see disassemble.log)");
        const nlohmann::json doc = nlohmann::json::parse(in);
        r.success = doc.at("success").get<bool>();
        r.status = doc.at("status").get<std::string>();
        r.timeS = doc.at("time_s").get<double>();
        r.steps = static_cast<long long>(doc.at("steps").size());
        r.tries = doc.at("tries").get<long long>();
        r.rounds = doc.at("rounds").get<long long>();
        r.checks = doc.at("collision_checks").get<long long>();
    } catch (const std::exception& e) {
        r.success = false;
        r.status = std::string("crash: exit ") + std::to_string(r.exitCode) + ": " + e.what();
        r.timeS = r.wallS;
    }
    return r;
}

/// DIR/<assembly>.sequence.log per assembly, in OMPL's benchmark log format (one "planner" per pair).
void writeLogs(const fs::path& out, const std::vector<Row>& rows, const nlohmann::json& config) {
    std::map<std::string, std::map<std::string, std::vector<Row>>> grouped;
    for (const Row& r : rows) grouped[r.key.assembly][r.key.pair()].push_back(r);
    static const char* kProps[] = {"collision checks INTEGER", "correct solution BOOLEAN", "memory REAL",
                                   "rounds INTEGER",           "run INTEGER",              "seed INTEGER",
                                   "solved BOOLEAN",           "steps INTEGER",            "time REAL",
                                   "tries INTEGER",            "wall time REAL"};
    char host[256] = "UNKNOWN";
    ::gethostname(host, sizeof host - 1);
    for (auto& [assembly, pairs] : grouped) {
        std::ostringstream o;
        double total = 0;
        long long rss = 0;
        for (auto& [p, rs] : pairs)
            for (const Row& r : rs) total += r.wallS, rss = std::max(rss, r.rssKb);
        o << "OMPL version " << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "." << OMPL_PATCH_VERSION << "\n"
          << "Experiment " << assembly << " (whole disassembly)\n0 experiment properties\nRunning on " << host << "\n"
          << "Starting at " << config.value("started", std::string()) << "\n<<<|\nwhole disassembly of " << assembly
          << ", sequence planner + part planner\n|>>>\n<<<|\n|>>>\n"
          << pairs.begin()->second.front().seed << " is the random seed\n"
          << config["time_limit"].get<double>() << " seconds per run\n" << (rss + 1023) / 1024 << " MB per run\n"
          << config["runs"].get<int>() << " runs per planner\n" << total << " seconds spent to collect the data\n"
          << "0 enum types\n" << pairs.size() << " planners\n";
        for (auto& [p, rs] : pairs) {
            std::sort(rs.begin(), rs.end(), [](const Row& a, const Row& b) { return a.key.run < b.key.run; });
            o << "geometric_" << p << "\n3 common properties\nsequence_planner = " << rs.front().key.sequence
              << "\npart_planner = " << rs.front().key.planner << "\nslice = " << config["slice"].get<double>()
              << "\n" << std::size(kProps) << " properties for each run\n";
            for (const char* prop : kProps) o << prop << "\n";
            o << rs.size() << " runs\n";
            for (const Row& r : rs)
                o << r.checks << "; " << (r.success ? 1 : 0) << "; " << static_cast<double>(r.rssKb) / 1024.0 << "; "
                  << r.rounds << "; " << r.key.run << "; " << r.seed << "; " << (r.success ? 1 : 0) << "; " << r.steps
                  << "; " << r.timeS << "; " << r.tries << "; " << r.wallS << "; \n";
            o << ".\n";
        }
        writeFileAtomic(out / (assembly + ".sequence.log"), o.str());
    }
}

std::string summary(const std::vector<Row>& rows) {
    std::map<std::pair<std::string, std::string>, std::vector<Row>> cells;
    for (const Row& r : rows) cells[{r.key.assembly, r.key.pair()}].push_back(r);
    std::string out = "assembly             sequence+planner       disassembled  median s (solved)  median steps\n";
    for (const auto& [k, rs] : cells) {
        std::vector<double> t;
        std::vector<long long> steps;
        for (const Row& r : rs)
            if (r.success) t.push_back(r.timeS), steps.push_back(r.steps);
        std::sort(t.begin(), t.end());
        std::sort(steps.begin(), steps.end());
        const std::string medianTime = t.empty() ? "-" : std::to_string(0.5 * (t[(t.size() - 1) / 2] + t[t.size() / 2]));
        const std::string medianSteps =
            steps.empty() ? "-" : std::to_string(0.5 * static_cast<double>(steps[(steps.size() - 1) / 2] + steps[steps.size() / 2]));
        char line[256];
        std::snprintf(line, sizeof line, "%-20s %-22s %5zu/%-7zu %17s  %12s\n", k.first.c_str(), k.second.c_str(),
                      t.size(), rs.size(), medianTime.c_str(), medianSteps.c_str());
        out += line;
    }
    return out;
}

}  // namespace

namespace {

std::vector<std::string> listOption(const Args& args, const std::string& name, const std::vector<std::string>& known,
                                    bool allowAll) {
    const auto v = args.get(name);
    if (!v) throw InputError("--" + name, "missing", "give a comma-separated list");
    if (allowAll && *v == "all") return known;
    std::vector<std::string> out;
    for (const std::string& item : split(*v, ',')) {
        if (item.empty()) continue;
        if (!known.empty() && std::find(known.begin(), known.end(), item) == known.end()) {
            std::string names;
            for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
            throw InputError("--" + name + " " + item, "unknown", "known: " + names);
        }
        if (std::find(out.begin(), out.end(), item) != out.end()) throw InputError("--" + name + " " + item, "listed twice");
        out.push_back(item);
    }
    if (out.empty()) throw InputError("--" + name, "empty list");
    return out;
}

/// The assemblies: the multi-part subfolders of a folder, or built-in names. name -> folder (empty: built-in).
std::vector<std::pair<std::string, fs::path>> assembliesOf(const std::string& value) {
    std::vector<std::pair<std::string, fs::path>> out;
    std::error_code ec;
    if (fs::is_directory(value, ec)) {
        std::vector<std::string> notes;
        for (const auto& s : bench::selectScenarios({}, {}, value, &notes)) out.push_back({s.name, s.assembly});
        return out;
    }
    for (const std::string& name : split(value, ',')) {
        if (name.empty()) continue;
        try {
            assets::makeAssembly(name);  // InputError for an unknown name
        } catch (const InputError&) {
            throw InputError("--assemblies " + name, "is neither a folder nor a built-in assembly",
                             "give a folder of multi-part assemblies, or names from `unbolt disassemble --list`");
        }
        out.push_back({name, fs::path()});
    }
    return out;
}

}  // namespace

int runBenchSequence(const std::vector<std::string>& argv) {
    const Args args(argv, {"sequence", "assemblies", "planners", "runs", "time-limit", "slice", "sequence-jobs", "shard", "out"},
                    {});
    if (args.help()) {
        std::printf("%s", kHelp);
        return 0;
    }
    std::vector<std::string> sequenceNames;
    for (const auto& s : sequence::sequencePlanners()) sequenceNames.push_back(s.name);
    const std::vector<std::string> sequences = listOption(args, "sequence", sequenceNames, true);
    const std::vector<std::string> planners = listOption(args, "planners", plannerRegistry().names(), false);
    const auto assembliesArg = args.get("assemblies");
    if (!assembliesArg) throw InputError("--assemblies", "missing", "give a folder of multi-part assemblies or built-in names");
    const auto assemblies = assembliesOf(*assembliesArg);
    const auto outArg = args.get("out");
    if (!outArg) throw InputError("--out", "missing", "name the folder for sequences.csv and the logs");
    const fs::path out = *outArg;
    nlohmann::json config = {{"time_limit", args.number("time-limit", 300.0, 1e-3, 1e7)},
                             {"slice", args.number("slice", 0.5, 1e-3, 1e7)},
                             {"sequence_jobs", args.integer("sequence-jobs", 1, 1, 256)},
                             {"runs", args.integer("runs", 10, 1, 1000000)}};
    int shardIndex = 1, shardCount = 1;
    if (const auto shard = args.get("shard")) {
        if (std::sscanf(shard->c_str(), "%d/%d", &shardIndex, &shardCount) != 2 || shardIndex < 1 || shardIndex > shardCount)
            throw InputError("--shard", "expects I/N with 1 <= I <= N, got \"" + *shard + "\"", "e.g. --shard 2/4");
    }
    fs::create_directories(out);
    const fs::path configFile = out / "sequence-bench.json";
    if (fs::exists(configFile)) {
        std::ifstream in(configFile);
        const nlohmann::json before = nlohmann::json::parse(in);
        const std::pair<const char*, const char*> kept[] = {
            {"time_limit", "--time-limit"}, {"slice", "--slice"}, {"sequence_jobs", "--sequence-jobs"}};
        for (const auto& [key, option] : kept)
            if (before.value(key, nlohmann::json()) != config[key])
                throw InputError(option,
                                 "is " + config[key].dump() + ", the bench in " + out.string() + " ran with " +
                                     before.value(key, nlohmann::json()).dump(),
                                 "resume with the same value, or use another --out");
        config["started"] = before.value("started", bench::nowIso());
    } else {
        config["started"] = bench::nowIso();
    }
    writeFileAtomic(configFile, config.dump(2) + "\n");
    const fs::path csv = out / "sequences.csv";
    std::vector<Row> rows = resumeRows(csv);
    std::map<Key, bool> done;
    for (const Row& r : rows) done[r.key] = true;
    // Run-major, as bench's run list: run 0 of every cell first.
    std::vector<std::pair<Key, fs::path>> todo;
    std::size_t index = 0, shardRuns = 0;
    for (int run = 0; run < config["runs"].get<int>(); ++run)
        for (const auto& [name, folder] : assemblies)
            for (const std::string& seq : sequences)
                for (const std::string& planner : planners) {
                    const Key key{name, seq, planner, run};
                    if (static_cast<int>(index++ % static_cast<std::size_t>(shardCount)) != shardIndex - 1) continue;
                    ++shardRuns;
                    if (!done.count(key)) todo.push_back({key, folder});
                }
    std::fprintf(stderr, "bench --sequence: %zu runs in this shard, %zu done before, %zu to run\n", shardRuns,
                 shardRuns - todo.size(), todo.size());
    for (std::size_t i = 0; i < todo.size(); ++i) {
        const auto& [key, folder] = todo[i];
        std::fprintf(stderr, "run %zu of %zu: %s %s+%s run %d...\n", i + 1, todo.size(), key.assembly.c_str(),
                     key.sequence.c_str(), key.planner.c_str(), key.run);
        const Row r = runOne(key, folder, folder.empty(), config,
                             out / "runs" / key.assembly / key.pair() / std::to_string(key.run));
        appendDurably(csv, r);
        rows.push_back(r);
    }
    writeLogs(out, rows, config);
    std::printf("%s", summary(rows).c_str());
    std::printf("wrote        %s, %s/<assembly>.sequence.log\n", csv.string().c_str(), out.string().c_str());
    return 0;
}

}  // namespace unbolt::cli
