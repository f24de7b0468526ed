// unbolt bench-merge: combines the outputs of `unbolt bench --shard I/N` (or of any benches with the same
// time limit) into one runs.csv, settings.json and one set of OMPL logs.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/BenchData.h"
#include "tools/unbolt/Commands.h"

namespace unbolt::cli {

namespace fs = std::filesystem;
using namespace bench;

namespace {
nlohmann::json readJsonFile(const fs::path& f) {
    std::ifstream in(f);
    if (!in) throw InputError(f.string(), "missing", "is this the --out folder of an `unbolt bench`?");
    try {
        return nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw InputError(f.string(), std::string("is not valid JSON: ") + e.what());
    }
}

const char* kMergeHelp =
    "usage: unbolt bench-merge --from DIR1,DIR2[,...] --out DIR\n\n"
    "Combines benches (typically the shards of one `unbolt bench --shard I/N` grid, run on different\n"
    "machines) into DIR: runs.csv (each scenario,clearance,planner,run once), bench.json, settings.json\n"
    "and the OMPL benchmark logs DIR/<scenario>.log. The inputs must share their time limit and --param. Reports\n"
    "runs that no input holds.\n\n"
    "  --from LIST          comma-separated bench output folders\n"
    "  --out DIR            output folder (created; may be one of the inputs)\n";

/// The benches being merged: their runs (each key once, the first input's), settings, grids and configuration.
struct Merge {
    std::vector<RunRow> rows;
    std::set<RunKey> seen;
    std::size_t duplicates = 0, conflicting = 0;
    Settings settings;
    nlohmann::json merged;
    std::vector<std::string> scenarios, planners;
    std::vector<BenchScenario> cells;  // the grid's scenarios and clearances, for the missing-run count
    std::optional<double> timeLimit;
    int runs = 0;

    /// Adds bench folder `d`; InputError when its time limit or parameters differ from the first one's.
    void add(const fs::path& d);
    void addGrid(const nlohmann::json& config);
    void addRuns(const fs::path& d);
};

void Merge::add(const fs::path& d) {
    const auto config = readJsonFile(d / "bench.json");
    const double t = config.value("time_limit", 0.0);
    if (timeLimit && std::abs(*timeLimit - t) > 1e-9 * std::max(1.0, t))
        throw InputError("--from " + d.string(), "was run with --time-limit " + shortNumber(t) + ", not " +
                                                     shortNumber(*timeLimit),
                         "merge only benches with the same time limit");
    const auto params = config.value("params", nlohmann::json::object());
    if (timeLimit && merged["params"] != params)
        throw InputError("--from " + d.string(), "was run with --param " + params.dump() + ", not " +
                                                     merged["params"].dump(),
                         "merge only benches with the same planner parameters");
    if (!timeLimit) {
        timeLimit = t;
        merged["started"] = config.value("started", "");
        merged["host"] = config.value("host", "");
        merged["params"] = params;
    } else if (merged["host"] != config.value("host", "")) {
        merged["host"] = "several (merged)";
    }
    runs = std::max(runs, config.value("runs", 0));
    addGrid(config);
    const Settings s = readSettings(d / "settings.json");
    for (const auto& [sc, byPlanner] : s.params)
        for (const auto& [p, params] : byPlanner) settings.params[sc].emplace(p, params);
    for (const auto& [sc, text] : s.setup) settings.setup.emplace(sc, text);
    addRuns(d);
}

void Merge::addGrid(const nlohmann::json& config) {
    for (const auto& s : config.value("scenarios", std::vector<std::string>{}))
        if (std::find(scenarios.begin(), scenarios.end(), s) == scenarios.end()) scenarios.push_back(s);
    std::vector<BenchScenario> mine;
    if (config.contains("cells") && config["cells"].is_array()) {
        for (const auto& c : config["cells"])
            mine.push_back({c.value("scenario", ""), c.value("clearance", 0.0), c.value("assembly", "")});
    } else {
        for (const auto& s : config.value("scenarios", std::vector<std::string>{})) mine.push_back({s, 0.0, {}});
    }
    for (const auto& c : mine)
        if (std::none_of(cells.begin(), cells.end(), [&](const BenchScenario& x) { return x.cell() == c.cell(); }))
            cells.push_back(c);
    for (const auto& p : config.value("planners", std::vector<std::string>{}))
        if (std::find(planners.begin(), planners.end(), p) == planners.end()) planners.push_back(p);
}

void Merge::addRuns(const fs::path& d) {
    std::map<RunKey, RunRow> byKey;
    for (const auto& r : rows) byKey[r.key] = r;
    for (const auto& r : readRunsCsv(d / "runs.csv")) {
        if (!seen.insert(r.key).second) {
            ++duplicates;
            const auto& first = byKey[r.key];
            if (first.solved != r.solved || first.seed != r.seed) ++conflicting;
            continue;
        }
        rows.push_back(r);
    }
}

std::vector<fs::path> inputFolders(const std::string& from) {
    std::vector<fs::path> inputs;
    std::string item;
    std::istringstream in(from);
    while (std::getline(in, item, ','))
        if (!item.empty()) inputs.emplace_back(item);
    if (inputs.empty()) throw InputError("--from", "empty list", "give at least one bench folder");
    for (const auto& d : inputs)
        if (!fs::is_directory(d)) throw InputError("--from " + d.string(), "is not a folder");
    return inputs;
}

}  // namespace

int runBenchMerge(const std::vector<std::string>& argv) {
    Args args(argv, {"from", "out"}, {});
    if (args.help()) {
        std::printf("%s", kMergeHelp);
        return 0;
    }
    const auto from = args.get("from");
    if (!from) throw InputError("--from", "missing", "give the bench folders to merge, comma-separated");
    const auto outOpt = args.get("out");
    if (!outOpt) throw InputError("--out", "missing", "name the folder for the merged bench");
    const std::vector<fs::path> inputs = inputFolders(*from);
    Merge m;
    for (const auto& d : inputs) m.add(d);
    auto& [rows, seen, duplicates, conflicting, settings, merged, scenarios, planners, cells, timeLimit, runs] = m;
    merged["time_limit"] = *timeLimit;
    merged["runs"] = runs;
    merged["scenarios"] = scenarios;
    merged["cells"] = nlohmann::json::array();
    for (const auto& c : cells) {
        nlohmann::json cell = {{"scenario", c.name}};
        if (c.clearance > 0.0) cell["clearance"] = c.clearance;
        if (!c.assembly.empty()) cell["assembly"] = c.assembly.string();
        merged["cells"].push_back(cell);
    }
    merged["planners"] = planners;
    merged["shard"] = "1/1";
    merged["merged_from"] = nlohmann::json::array();
    for (const auto& d : inputs) merged["merged_from"].push_back(fs::absolute(d).string());

    const fs::path out = *outOpt;
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw InputError("--out " + out.string(), "cannot create the folder: " + ec.message());
    writeRunsCsv(out / "runs.csv", rows);
    writeSettings(out / "settings.json", settings);
    writeFileAtomic(out / "bench.json", merged.dump(2) + "\n");
    const auto logs = writeOmplLogs(out, rows, settings,
                                    LogMeta{merged["host"].get<std::string>(), merged["started"].get<std::string>(),
                                            *timeLimit, runs});
    std::size_t missing = 0;
    for (const auto& k : runList(cells, planners, runs))
        if (!seen.count(k)) ++missing;
    std::printf("%s", summaryTable(rows).c_str());
    for (const auto& [cell, why] : loadFailures(settings)) std::printf("not loaded   %s: %s\n", cell.c_str(), why.c_str());
    std::printf("merged       %zu runs from %zu folders into %s (%zu logs)\n", rows.size(), inputs.size(), out.c_str(),
                logs.size());
    if (duplicates)
        std::printf("duplicates   %zu runs held by more than one input (first kept%s)\n", duplicates,
                    conflicting ? (", " + std::to_string(conflicting) + " of them differ").c_str() : "");
    if (missing)
        std::printf("missing      %zu of the %zu runs of the grid (%s x %zu planners x %d runs)\n", missing,
                    cells.size() * planners.size() * static_cast<std::size_t>(runs), gridText(cells).c_str(),
                    planners.size(), runs);
    else
        std::printf("complete     every run of the grid is present\n");
    return 0;
}

}  // namespace unbolt::cli
