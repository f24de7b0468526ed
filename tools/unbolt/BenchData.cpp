#include "tools/unbolt/BenchData.h"

#include "tools/unbolt/Args.h"

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <set>
#include <sstream>

#include "assets/Scenarios.h"
#include "registry/PlannerRegistry.h"
#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "core/AssemblyFolder.h"
#include "core/MeshIO.h"
#include "core/Problem.h"

namespace unbolt::cli::bench {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string cur;
    std::istringstream in(s);
    while (std::getline(in, cur, sep)) out.push_back(cur);
    if (!s.empty() && s.back() == sep) out.emplace_back();
    return out;
}

std::string num(double v) {
    if (!std::isfinite(v)) return "nan";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

/// An empty log field (NULL in the database) for a value that is not there.
std::string optionalNum(double v) { return std::isfinite(v) ? num(v) : std::string(); }

// unbolt's statuses that OMPL's enum has no word for come after OMPL's own values.
const std::vector<std::string>& extraStatuses() {
    static const std::vector<std::string> s = {"Path failed revalidation", "Already separated"};
    return s;
}

}  // namespace

std::string cellName(const std::string& scenario, double clearance) {
    return clearance > 0.0 ? scenario + "@" + num(clearance) : scenario;
}

std::uint32_t runSeed(const RunKey& key) {
    const std::string s = key.scenario + "\n" + (key.clearance > 0.0 ? "c=" + num(key.clearance) + "\n" : "") +
                          key.planner + "\n" + std::to_string(key.run);
    std::uint32_t h = 2166136261u;  // FNV-1a
    for (unsigned char c : s) {
        h ^= c;
        h *= 16777619u;
    }
    h &= 0x7fffffffu;
    return h == 0 ? 1u : h;  // OMPL ignores seed 0
}

std::vector<BenchScenario> selectScenarios(const std::vector<std::string>& builtins, const std::vector<double>& clearances,
                                           const std::filesystem::path& assemblies, std::vector<std::string>* notes) {
    namespace fs = std::filesystem;
    std::vector<BenchScenario> out;
    for (const auto& name : builtins) {
        if (clearances.empty()) {
            out.push_back({name, 0.0, {}});
            continue;
        }
        const assets::ScenarioInfo* info = assets::findScenario(name);
        const double maxClearance = info ? info->maxClearance : 0.0;
        std::string skipped;
        for (double c : clearances) {
            if (c > maxClearance)
                skipped += (skipped.empty() ? "" : ", ") + num(c);
            else
                out.push_back({name, c, {}});
        }
        if (!skipped.empty() && notes)
            notes->push_back(name + ": clearance " + skipped + " mm skipped (above its maximum of " + num(maxClearance) +
                             " mm)");
    }
    if (assemblies.empty()) return out;
    std::error_code ec;
    if (!fs::is_directory(assemblies, ec))
        throw InputError("--assemblies " + assemblies.string(), "is not a folder",
                         "give a folder whose subfolders are assembly folders (0.obj, 1.obj, ...)");
    std::vector<std::string> names;
    std::size_t ignored = 0;
    for (const auto& entry : fs::directory_iterator(assemblies, ec)) {
        if (!entry.is_directory()) continue;
        bool meshes = false;
        for (const auto& f : fs::directory_iterator(entry.path(), ec)) {
            const std::string stem = f.path().stem().string();
            meshes = meshes || (f.is_regular_file() && !stem.empty() &&
                                stem.find_first_not_of("0123456789") == std::string::npos &&
                                isMeshFileExtension(f.path().extension().string()));
        }
        const std::string name = entry.path().filename().string();
        if (!meshes || name.empty() || name[0] == '.') {
            ++ignored;
            continue;
        }
        if (name.find_first_of(",\n\"") != std::string::npos)
            throw InputError("--assemblies " + entry.path().string(), "the folder name holds a comma or quote, which "
                             "runs.csv cannot carry", "rename the folder");
        if (std::find(builtins.begin(), builtins.end(), name) != builtins.end())
            throw InputError("--assemblies " + entry.path().string(),
                             "has the name of a built-in scenario of this bench (the runs would mix)",
                             "rename the folder, or drop " + name + " from --scenarios");
        names.push_back(name);
    }
    if (ec) throw InputError("--assemblies " + assemblies.string(), "cannot be read: " + ec.message());
    if (names.empty())
        throw InputError("--assemblies " + assemblies.string(), "holds no assembly folder",
                         "each subfolder needs its parts as 0.obj, 1.obj, ... (see `unbolt export`)");
    std::sort(names.begin(), names.end());
    for (const auto& n : names) out.push_back({n, 0.0, fs::absolute(assemblies / n).lexically_normal()});
    if (notes && !clearances.empty())
        notes->push_back("assemblies run as they are: --clearances applies to built-in scenarios only");
    if (notes && ignored)
        notes->push_back(std::to_string(ignored) + " subfolder" + (ignored > 1 ? "s" : "") + " of " +
                         assemblies.string() + " without numbered mesh files ignored");
    return out;
}

std::vector<RunKey> runList(const std::vector<BenchScenario>& scenarios, const std::vector<std::string>& planners,
                            int runs, int shardIndex, int shardCount) {
    std::vector<RunKey> out;
    std::size_t index = 0;
    for (int r = 0; r < runs; ++r)
        for (const auto& s : scenarios)
            for (const auto& p : planners) {
                if (static_cast<int>(index % static_cast<std::size_t>(shardCount)) == shardIndex - 1)
                    out.push_back({s.name, p, r, s.clearance});
                ++index;
            }
    return out;
}

std::vector<RunKey> runList(const std::vector<std::string>& scenarios, const std::vector<std::string>& planners,
                            int runs, int shardIndex, int shardCount) {
    std::vector<BenchScenario> cells;
    for (const auto& s : scenarios) cells.push_back({s, 0.0, {}});
    return runList(cells, planners, runs, shardIndex, shardCount);
}

double runWallBound(double timeLimit) { return 1.5 * timeLimit + 60.0; }

std::string selfExe() {
    std::error_code ec;
    auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) throw std::runtime_error("cannot find the unbolt executable (/proc/self/exe): " + ec.message());
    return p.string();
}

std::string nowIso() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    ::localtime_r(&t, &tm);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
    return buf;
}

const char* kRunsCsvHeader =
    "scenario,planner,run,seed,solved,status,time_s,iterations,collision_checks,path_length,path_valid,exit_code,"
    "max_rss_kb,wall_s,simplified_length,simplification_time_s,clearance,end";

std::string toCsvLine(const RunRow& r) {
    std::string status = r.status;
    std::replace(status.begin(), status.end(), ',', ';');
    std::replace(status.begin(), status.end(), '\n', ' ');
    std::ostringstream o;
    o << r.key.scenario << "," << r.key.planner << "," << r.key.run << "," << r.seed << "," << (r.solved ? 1 : 0)
      << "," << status << "," << num(r.timeS) << "," << r.iterations << "," << r.collisionChecks << ","
      << num(r.pathLength) << "," << (r.pathValid ? 1 : 0) << "," << r.exitCode << "," << r.maxRssKb << ","
      << num(r.wallS) << "," << num(r.simplifiedLength) << "," << num(r.simplificationTimeS) << ","
      << (r.key.clearance > 0.0 ? num(r.key.clearance) : std::string()) << ",end";
    return o.str();
}

std::optional<RunRow> parseCsvLine(const std::string& line) {
    // The trailing "end" field marks a line written in full (a kill can cut the last line short).
    // Older benches: 15 fields (no simplification, no clearance), 16 (clearance only), 17 (simplification only).
    auto f = split(line, ',');
    if (f.size() == 15 || f.size() == 16) f.insert(f.begin() + 14, 2, std::string());
    if (f.size() == 17) f.insert(f.begin() + 16, std::string());
    if (f.size() != 18 || f[0] == "scenario" || f[17] != "end") return std::nullopt;
    try {
        RunRow r;
        std::size_t pos = 0;
        r.key.scenario = f[0];
        r.key.clearance = f[16].empty() ? 0.0 : std::stod(f[16]);
        if (!(r.key.clearance >= 0.0) || !std::isfinite(r.key.clearance)) return std::nullopt;
        r.key.planner = f[1];
        r.key.run = std::stoi(f[2], &pos);
        r.seed = static_cast<std::uint32_t>(std::stoul(f[3]));
        r.solved = f[4] == "1";
        r.status = f[5];
        r.timeS = std::stod(f[6]);
        r.iterations = std::stoll(f[7]);
        r.collisionChecks = std::stoll(f[8]);
        r.pathLength = std::stod(f[9]);
        r.pathValid = f[10] == "1";
        r.exitCode = std::stoi(f[11]);
        r.maxRssKb = std::stoll(f[12]);
        r.wallS = std::stod(f[13]);
        r.simplifiedLength = f[14].empty() ? 0.0 : std::stod(f[14]);
        r.simplificationTimeS = f[15].empty() ? 0.0 : std::stod(f[15]);
        if (r.key.scenario.empty() || r.key.planner.empty() || r.key.run < 0) return std::nullopt;
        return r;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

std::vector<RunRow> readRunsCsv(const std::filesystem::path& file, std::size_t* dropped) {
    std::vector<RunRow> rows;
    std::size_t bad = 0;
    std::ifstream in(file);
    if (in) {
        std::set<RunKey> seen;
        std::string line;
        bool first = true;
        while (std::getline(in, line)) {
            const bool header = first && line.rfind("scenario,", 0) == 0;
            first = false;
            if (header || line.empty()) continue;
            auto r = parseCsvLine(line);
            if (!r || !seen.insert(r->key).second) {
                ++bad;
                continue;
            }
            rows.push_back(*r);
        }
    }
    if (dropped) *dropped = bad;
    return rows;
}

void writeRunsCsv(const std::filesystem::path& file, const std::vector<RunRow>& rows) {
    std::string text = std::string(kRunsCsvHeader) + "\n";
    for (const auto& r : rows) text += toCsvLine(r) + "\n";
    writeFileAtomic(file, text);
}

namespace {
std::string statusName(int status) {
    using PS = ompl::base::PlannerStatus;
    if (status == PS::ABORT) return "Abort";  // OMPL's asString() says "Unknown status", as for UNKNOWN
    return PS(static_cast<PS::StatusType>(status)).asString();
}
}  // namespace

int statusEnumValue(const RunRow& row) {
    using PS = ompl::base::PlannerStatus;
    for (int i = 0; i < PS::TYPE_COUNT; ++i)
        if (statusName(i) == row.status) return i;
    if (row.status == "invalid-start") return PS::INVALID_START;
    if (row.status == "path-failed-revalidation") return PS::TYPE_COUNT;
    if (row.status == "already-separated") return PS::TYPE_COUNT + 1;
    if (row.status.rfind("crash", 0) == 0) return PS::CRASH;
    return PS::UNKNOWN;
}

Settings readSettings(const std::filesystem::path& file) {
    Settings s;
    std::ifstream in(file);
    if (!in) return s;
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw InputError(file.string(), std::string("is not valid JSON: ") + e.what(), "delete it to rebuild it");
    }
    if (j.contains("params")) s.params = j["params"].get<decltype(s.params)>();
    if (j.contains("setup")) s.setup = j["setup"].get<decltype(s.setup)>();
    return s;
}

void writeSettings(const std::filesystem::path& file, const Settings& s) {
    nlohmann::json j;
    j["params"] = s.params;
    j["setup"] = s.setup;
    writeFileAtomic(file, j.dump(1) + "\n");
}

namespace {
const std::string kLoadFailed = "failed to load: ";
}

std::map<std::string, std::string> loadFailures(const Settings& settings) {
    std::map<std::string, std::string> out;
    for (const auto& [cell, setup] : settings.setup)
        if (setup.rfind(kLoadFailed, 0) == 0) out[cell] = setup.substr(kLoadFailed.size());
    return out;
}

void completeSettings(Settings& settings, const std::vector<BenchScenario>& scenarios,
                      const std::vector<std::string>& planners, const PlannerParams& overrides) {
    for (const auto& s : scenarios) {
        const std::string name = s.cell();
        bool missing = !settings.setup.count(name) || settings.setup[name].rfind(kLoadFailed, 0) == 0;
        for (const auto& p : planners) missing = missing || !settings.params[name].count(p);
        if (!missing) continue;
        ExtractionProblem problem;
        try {
            if (!s.assembly.empty())
                problem = makeProblem(loadAssembly(s.assembly));
            else
                problem = makeProblem(assets::makeScenario(s.name, s.clearance > 0.0 ? std::optional<double>(s.clearance)
                                                                                     : std::nullopt)
                                          .scene);
        } catch (const std::exception& e) {
            if (s.assembly.empty()) throw;  // a built-in scenario that does not build is a bug, not a user's folder
            std::string why = e.what();
            std::replace(why.begin(), why.end(), '\n', ' ');
            settings.setup[name] = kLoadFailed + why;
            continue;
        }
        settings.setup[name] = describe(problem);
        for (const auto& p : planners) {
            if (settings.params[name].count(p)) continue;
            std::map<std::string, std::string> params;
            PlannerContext context{problem.si, problem.scale, &problem};
            ompl::base::PlannerPtr planner;
            try {
                planner = plannerRegistry().create(p, context);
            } catch (const std::exception& e) {
                settings.params[name][p] = {{"error", e.what()}};
                continue;
            }
            setPlannerParams(*planner, p, overrides);  // the logs list the values the runs plan with
            try {
                planner->params().getParams(params);
                problem.si->params().getParams(params);
            } catch (const std::exception& e) {
                params["error"] = e.what();
            }
            settings.params[name][p] = params;
        }
    }
}

std::vector<std::filesystem::path> writeOmplLogs(const std::filesystem::path& dir, const std::vector<RunRow>& rows,
                                                 const Settings& settings, const LogMeta& meta) {
    // scenario -> planner -> rows (planners in first-seen order, runs sorted)
    std::map<std::string, std::vector<std::string>> plannerOrder;
    std::map<std::string, std::map<std::string, std::vector<RunRow>>> grouped;
    for (const auto& r : rows) {
        auto& order = plannerOrder[r.key.cell()];
        if (std::find(order.begin(), order.end(), r.key.planner) == order.end()) order.push_back(r.key.planner);
        grouped[r.key.cell()][r.key.planner].push_back(r);
    }
    static const char* kProperties[] = {"approximate solution BOOLEAN", "collision checks INTEGER",
                                        "correct solution BOOLEAN",     "iterations INTEGER",
                                        "memory REAL",                  "run INTEGER",
                                        "seed INTEGER",                 "simplification time REAL",
                                        "simplified solution length REAL", "solution length REAL",
                                        "solved BOOLEAN",               "status ENUM",
                                        "time REAL",                    "wall time REAL"};
    std::vector<std::filesystem::path> written;
    for (auto& [scenario, byPlanner] : grouped) {
        std::ostringstream o;
        double total = 0.0;
        for (auto& [p, rs] : byPlanner)
            for (const auto& r : rs) total += r.wallS;
        o << "OMPL version " << OMPL_MAJOR_VERSION << "." << OMPL_MINOR_VERSION << "." << OMPL_PATCH_VERSION << "\n";
        o << "Experiment " << scenario << "\n";
        o << "0 experiment properties\n";
        o << "Running on " << (meta.host.empty() ? "UNKNOWN" : meta.host) << "\n";
        o << "Starting at " << meta.startedIso << "\n";
        auto setup = settings.setup.count(scenario) ? settings.setup.at(scenario) : std::string("unbolt scenario\n");
        if (setup.empty() || setup.back() != '\n') setup += "\n";
        o << "<<<|\n" << setup << "Benchmarked by unbolt bench\n|>>>\n";
        o << "<<<|\n|>>>\n";  // cpuinfo
        // Every run has its own seed (the "seed" property): the header gives the first run's. OMPL's "MB per run"
        // is a memory limit; there is none, so it holds the largest resident memory a run of the log measured.
        std::uint32_t firstSeed = 0;
        long long maxRssKb = 0;
        int firstRun = -1;
        for (const auto& p : plannerOrder[scenario])
            for (const auto& r : byPlanner[p]) {
                if (firstRun < 0 || r.key.run < firstRun) {
                    firstRun = r.key.run;
                    firstSeed = r.seed;
                }
                maxRssKb = std::max(maxRssKb, r.maxRssKb);
            }
        o << firstSeed << " is the random seed\n";
        o << num(meta.timeLimit) << " seconds per run\n";
        o << static_cast<long long>(std::ceil(static_cast<double>(maxRssKb) / 1024.0)) << " MB per run\n";
        o << meta.runsPerPlanner << " runs per planner\n";
        o << num(total) << " seconds spent to collect the data\n";
        o << "1 enum type\nstatus";
        for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
            o << "|" << statusName(i);
        for (const auto& e : extraStatuses()) o << "|" << e;
        o << "\n";
        o << byPlanner.size() << " planners\n";
        for (const auto& p : plannerOrder[scenario]) {
            auto& rs = byPlanner[p];
            std::sort(rs.begin(), rs.end(), [](const RunRow& a, const RunRow& b) { return a.key.run < b.key.run; });
            o << "geometric_" << p << "\n";
            std::map<std::string, std::string> params;
            if (settings.params.count(scenario) && settings.params.at(scenario).count(p))
                params = settings.params.at(scenario).at(p);
            o << params.size() << " common properties\n";
            for (const auto& [k, v] : params) {
                std::string value = v;
                std::replace(value.begin(), value.end(), '\n', ' ');
                o << k << " = " << value << "\n";
            }
            o << std::size(kProperties) << " properties for each run\n";
            for (const char* prop : kProperties) o << prop << "\n";
            o << rs.size() << " runs\n";
            for (const auto& r : rs) {
                o << 0 << "; " << r.collisionChecks << "; " << (r.solved && r.pathValid ? 1 : 0) << "; " << r.iterations
                  << "; " << num(static_cast<double>(r.maxRssKb) / 1024.0) << "; " << r.key.run << "; " << r.seed
                  << "; " << optionalNum(r.simplificationTimeS) << "; "
                  << (r.solved ? optionalNum(r.simplifiedLength) : std::string())
                  << "; " << (r.solved ? num(r.pathLength) : std::string()) << "; " << (r.solved ? 1 : 0) << "; "
                  << statusEnumValue(r) << "; " << num(r.timeS) << "; " << num(r.wallS) << "; \n";
            }
            o << ".\n";
        }
        const auto file = dir / (scenario + ".log");
        writeFileAtomic(file, o.str());
        written.push_back(file);
    }
    return written;
}

std::string gridText(const std::vector<BenchScenario>& cells) {
    std::set<std::string> names;
    std::set<double> clearances;
    for (const auto& c : cells) {
        names.insert(c.name);
        clearances.insert(c.clearance);
    }
    const auto count = [](std::size_t n, const char* what) {
        return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
    };
    if (clearances.size() <= 1) return count(names.size(), "scenario");
    if (names.size() * clearances.size() == cells.size())
        return count(names.size(), "scenario") + " x " + count(clearances.size(), "clearance");
    return count(cells.size(), "scenario-clearance pair") + " (" + count(names.size(), "scenario") + ")";
}

std::string summaryTable(const std::vector<RunRow>& rows) {
    std::map<std::string, std::map<std::string, std::vector<const RunRow*>>> g;
    std::vector<std::string> planners;
    for (const auto& r : rows) {
        g[r.key.cell()][r.key.planner].push_back(&r);
        if (std::find(planners.begin(), planners.end(), r.key.planner) == planners.end())
            planners.push_back(r.key.planner);
    }
    int width = 14;
    for (const auto& [s, byPlanner] : g) width = std::max(width, static_cast<int>(s.size()) + 1);
    // Every column as wide as its longest entry, right-aligned, so headers and cells line up.
    std::map<std::string, std::map<std::string, std::string>> cellText;
    std::vector<int> columns;
    for (const auto& p : planners) {
        int column = static_cast<int>(p.size());
        for (const auto& [s, byPlanner] : g) {
            auto it = byPlanner.find(p);
            std::string text = "-";
            if (it != byPlanner.end()) {
                std::vector<double> t;
                for (const auto* r : it->second)
                    if (r->solved) t.push_back(r->timeS);
                std::sort(t.begin(), t.end());
                text = std::to_string(t.size()) + "/" + std::to_string(it->second.size());
                if (const std::size_t n = t.size())
                    text += " " + readableSeconds(n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]));
            }
            column = std::max(column, static_cast<int>(text.size()));
            cellText[s][p] = text;
        }
        columns.push_back(column);
    }
    std::ostringstream o;
    char buf[512];
    std::snprintf(buf, sizeof buf, "%-*s", width, "solved/runs");
    o << buf;
    for (std::size_t i = 0; i < planners.size(); ++i) {
        std::snprintf(buf, sizeof buf, "  %*s", columns[i], planners[i].c_str());
        o << buf;
    }
    o << "\n";
    for (const auto& [s, byPlanner] : g) {
        std::snprintf(buf, sizeof buf, "%-*s", width, s.c_str());
        o << buf;
        for (std::size_t i = 0; i < planners.size(); ++i) {
            std::snprintf(buf, sizeof buf, "  %*s", columns[i], cellText[s][planners[i]].c_str());
            o << buf;
        }
        o << "\n";
    }
    o << "(median planning time of the solved runs)\n";
    return o.str();
}

}  // namespace unbolt::cli::bench
