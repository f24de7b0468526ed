#include "tools/unbolt/OmplAppCli.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>

#include "assets/Scenarios.h"
#include "registry/PlannerParams.h"
#include "registry/PlannerRegistry.h"
#include "core/AtomicFile.h"
#include "core/DisassembledGoal.h"
#include "core/Errors.h"
#include "core/OmplAppProblem.h"
#include "core/ReversedPlanner.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/SceneSource.h"

namespace unbolt::cli {

namespace fs = std::filesystem;

std::shared_ptr<Scene> loadProblemFile(const std::string& file, const LoadOptions& options) {
    auto scene = loadOmplAppProblem(file, options, plannerRegistry().names());
    for (const auto& p : scene->omplApp->unmappedPlanners)
        std::fprintf(stderr, "%s: [planner] %s: unbolt has no such planner (skipped; `unbolt scenarios --planners`)\n",
                     file.c_str(), p.c_str());
    return scene;
}

PlannerParams problemPlannerParams(const ExtractionProblem& problem, const PlanRequest& request) {
    if (!problem.scene || !problem.scene->omplApp) return request.params;
    const OmplAppSource& source = *problem.scene->omplApp;
    const auto names = plannerRegistry().names();
    const OmplAppPlanner* instance = nullptr;
    for (const auto& p : source.config.planners) {
        if (mapOmplAppPlanner(p.name, names) != request.planner) continue;
        if (!instance) {
            instance = &p;
            continue;
        }
        std::fprintf(stderr, "%s:%ld: [planner] %s: another instance of %s; unbolt plans the first (line %ld)\n",
                     source.file.c_str(), p.line, p.name.c_str(), request.planner.c_str(), instance->line);
    }
    if (!instance || instance->options.empty()) return request.params;
    const PlannerContext context{problem.si, problem.scale, &problem};
    const ompl::base::PlannerPtr probe = plannerRegistry().create(request.planner, context);
    PlannerParams params;
    for (const auto& option : instance->options) {
        const std::string at = source.file + ":" + std::to_string(option.line) + ": [planner] " + instance->name +
                               "." + option.name;
        try {
            setPlannerParams(*probe, request.planner, {{option.name, option.value}});
        } catch (const InputError& e) {
            const std::string what = std::string(e.what()).substr(e.where().size() + 2);
            throw InputError(at, what, "fix or remove the option");
        }
        params[option.name] = option.value;  // a repeated option: the last one counts, as in OMPL.app
    }
    for (const auto& [name, value] : request.params) {
        if (params.count(name) && params[name] != value)
            std::fprintf(stderr, "%s: [planner] %s.%s = %s (instance of line %ld): --param %s=%s given on the command "
                         "line wins\n",
                         source.file.c_str(), instance->name.c_str(), name.c_str(), params[name].c_str(), instance->line,
                         name.c_str(), value.c_str());
        params[name] = value;
    }
    return params;
}

std::shared_ptr<const Scene> insertionScene(const Args& args, const std::shared_ptr<const Scene>& scene) {
    const auto name = args.get("scenario");
    if (!name)
        throw InputError("--insert", "needs a built-in scenario (--scenario NAME): its reference path gives the "
                                     "extracted pose",
                         "for an assembly folder or a .cfg, give the goal pose in scenario.json \"goal\" or goal.*");
    const std::vector<Pose> reference = referencePoses(args);
    auto inserted = std::make_shared<Scene>(*scene);
    inserted->start = reference.back();
    GoalPose assembled;  // the assembled pose, within OMPL's threshold (or --goal-tolerance)
    inserted->goal = assembled;
    return inserted;
}

ompl::base::PlannerPtr insertionPlanner(const Args& args, ompl::base::PlannerPtr planner,
                                        const ExtractionProblem& problem) {
    const std::string direction = args.get("insert-direction", "reverse");
    if (direction == "forward") return planner;
    if (direction != "reverse")
        throw InputError("--insert-direction " + direction, "is neither reverse nor forward",
                         "reverse (plan out of the assembly, then run the path backwards; default) or forward");
    // Out of the assembly to "disassembled" (the extraction), then on to the extracted pose, then backwards.
    const bool rotation = problem.rotation;
    auto escape = std::make_shared<DisassembledGoal>(
        problem.si, problem.scene, [rotation](const ompl::base::State* st) { return poseFromState(st, rotation); });
    return std::make_shared<ReversedPlanner>(std::move(planner), escape);
}

std::optional<std::vector<Pose>> readOmplAppPathFile(const std::string& file, const Scene& scene, bool rotation) {
    if (fs::path(file).extension() != ".path") return std::nullopt;
    std::ifstream in(file);
    if (!in) throw InputError(file, "cannot be read", "check the path");
    std::stringstream ss;
    ss << in.rdbuf();
    return parseOmplAppPath(ss.str(), file, scene, rotation);
}

void writeOmplAppPathFile(const std::string& file, const std::vector<Pose>& path, const Scene& scene) {
    writeFileAtomic(file, formatOmplAppPath(path, scene));
}

std::string describeOmplApp(const Scene& scene) {
    if (!scene.omplApp) return {};
    const OmplAppSource& s = *scene.omplApp;
    std::ostringstream out;
    out.precision(10);
    const auto list = [](const std::vector<std::string>& v) {
        std::string out;
        for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
        return out.empty() ? std::string("none") : out;
    };
    out << "problem file " << s.file << "\n";
    out << "robot centre " << s.frame.robotCenter.transpose() << " (OMPL.app's: mean vertex of " << s.config.robot
        << ")\n";
    out << "planners     " << list(s.planners) << " (unmapped: " << list(s.unmappedPlanners) << ")\n";
    for (const auto& p : s.config.planners)
        if (!p.options.empty()) {
            std::vector<std::string> options;
            for (const auto& o : p.options) options.push_back(o.name + "=" + o.value);
            out << "options      " << p.name << " (line " << p.line << "): " << list(options) << "\n";
        }
    if (s.config.timeLimit || s.config.runCount)
        out << "benchmark    time_limit " << s.config.timeLimit.value_or(0) << " s, run_count "
            << s.config.runCount.value_or(0) << "\n";
    if (!s.config.ignored.empty()) out << "not used     " << list(s.config.ignored) << "\n";
    return out.str();
}

bool isProblemFile(const fs::path& source) { return source.extension() == ".cfg"; }

std::pair<double, int> ProblemBench::defaults() const {
    std::pair<double, int> out{0.0, 0};
    for (const auto& [cell, t] : timeLimits) out.first = std::max(out.first, t);
    for (const auto& [cell, n] : runs) out.second = std::max(out.second, n);
    return out;
}

double ProblemBench::timeLimit(const std::string& cell, double fallback) const {
    const auto it = timeLimits.find(cell);
    return it == timeLimits.end() ? fallback : it->second;
}

std::vector<bench::RunKey> ProblemBench::keep(std::vector<bench::RunKey> list) const {
    list.erase(std::remove_if(list.begin(), list.end(),
                              [&](const bench::RunKey& k) {
                                  const auto it = runs.find(k.cell());
                                  return it != runs.end() && k.run >= it->second;
                              }),
               list.end());
    return list;
}

void ProblemBench::describe(const std::string& cell, nlohmann::json& entry) const {
    if (timeLimits.count(cell)) entry["time_limit"] = timeLimits.at(cell);
    if (runs.count(cell)) entry["runs"] = runs.at(cell);
}

std::string ProblemBench::benchArgs(const std::function<std::string(const std::string&)>& quote, int gridRuns,
                                    const std::string& gridTimeLimit) const {
    std::string out;
    if (!folder.empty()) out += "--problems " + quote(folder.string()) + " ";
    if (folder.empty() || runsGiven) out += "--runs " + std::to_string(gridRuns) + " ";
    if (folder.empty() || timeLimitGiven) out += "--time-limit " + gridTimeLimit + " ";
    return out;
}

void ProblemBench::rewriteMergedLogs(const fs::path& out) const {
    if (folder.empty()) return;
    std::ifstream in(out / "bench.json");
    const nlohmann::json merged = nlohmann::json::parse(in, nullptr, false);
    if (merged.is_discarded()) throw InputError((out / "bench.json").string(), "is not valid JSON", "merge again");
    const bench::LogMeta meta{merged.value("host", std::string()), merged.value("started", std::string()),
                              merged.value("time_limit", 0.0), merged.value("runs", 0)};
    writeLogs(out, bench::readRunsCsv(out / "runs.csv"), bench::readSettings(out / "settings.json"), meta);
}

void ProblemBench::writeLogs(const fs::path& dir, const std::vector<bench::RunRow>& rows,
                             const bench::Settings& settings, const bench::LogMeta& meta) const {
    std::set<std::string> cells;
    for (const auto& [c, t] : timeLimits) cells.insert(c);
    for (const auto& [c, n] : runs) cells.insert(c);
    for (const auto& cell : cells) {
        std::vector<bench::RunRow> mine;
        for (const auto& r : rows)
            if (r.key.cell() == cell) mine.push_back(r);
        if (mine.empty()) continue;
        bench::LogMeta m = meta;
        m.timeLimit = timeLimit(cell, meta.timeLimit);
        if (runs.count(cell)) m.runsPerPlanner = runs.at(cell);
        bench::writeOmplLogs(dir, mine, settings, m);
    }
}

ProblemBench addProblemScenarios(const std::string& folder, bool timeLimitGiven, bool runsGiven,
                                 std::vector<bench::BenchScenario>& cells) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw InputError("--problems " + folder, "is not a folder", "pass a folder holding OMPL.app .cfg files");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(folder))
        if (e.is_regular_file() && isProblemFile(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty())
        throw InputError("--problems " + folder, "holds no .cfg file", "put OMPL.app problem files (.cfg) there");
    ProblemBench own;
    own.folder = fs::absolute(folder).lexically_normal();
    own.timeLimitGiven = timeLimitGiven;
    own.runsGiven = runsGiven;
    for (const auto& f : files) {
        const OmplAppConfig cfg = readOmplAppConfig(f.string());
        bench::BenchScenario c;
        c.name = cfg.name.empty() ? f.stem().string() : cfg.name;
        c.assembly = fs::absolute(f).lexically_normal();
        for (const auto& other : cells)
            if (other.name == c.name)
                throw InputError(f.string() + ": [problem] name",
                                 "\"" + c.name + "\" is already a scenario of this bench" +
                                     (other.assembly.empty() ? "" : " (" + other.assembly.string() + ")"),
                                 "give each problem its own name");
        if (!timeLimitGiven && cfg.timeLimit) own.timeLimits[c.cell()] = *cfg.timeLimit;
        if (!runsGiven && cfg.runCount) own.runs[c.cell()] = static_cast<int>(std::min<long>(*cfg.runCount, 1000000));
        cells.push_back(c);
    }
    return own;
}

}  // namespace unbolt::cli
