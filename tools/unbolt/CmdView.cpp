// `unbolt view`: writes view.html for a plan or disassemble output folder, or for a scene and a path file.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "assets/Scenarios.h"
#include "core/AssemblyFolder.h"
#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "sim/PathFile.h"
#include "assets/Assemblies.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/SceneSource.h"
#include "tools/view/PlannerFile.h"
#include "tools/view/ViewPage.h"

namespace unbolt::cli {

namespace fs = std::filesystem;

namespace {

const char* kViewHelp =
    "usage: unbolt view DIR [options]\n"
    "       unbolt view (--scenario NAME | --assembly DIR) --path FILE --out DIR [options]\n\n"
    "Writes DIR/view.html: one self-contained page (no network; three.js from Debian's libjs-three inlined, the\n"
    "meshes compressed and embedded) to turn the assembly, play or scrub the moving part along its path with its\n"
    "time and pose, the path coloured by clearance (its minimum marked), the raw path, the convex pieces,\n"
    "translucent fixed parts, a section plane and the planner's tree (sampled). DIR is the --out folder of\n"
    "`unbolt plan` (result.json; planner.json for the tree and the raw path) or of `unbolt disassemble`\n"
    "(sequence.json: the parts leave one after the other). The scene is the one result.json names (a built-in\n"
    "at the clearance its bench folder <scenario>@<clearance> gives, or the assembly folder); the scene options\n"
    "override it. Parts above --display-triangles are decimated for display (never for a verdict).\n\n"
    "%s"
    "  --path FILE                  a path (path.csv of `unbolt plan`) instead of a plan folder; needs --out\n"
    "  --out DIR                    where view.html goes (default: DIR)\n"
    "  --display-triangles N        triangles per part at most, as drawn (default %zu)\n"
    "  --no-clearance               do not sample the clearance along the path (it loads the collision model)\n";

nlohmann::json readJson(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string(), "cannot be read");
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(file.string(), std::string("is not valid JSON: ") + e.what(),
                         "write it again with `unbolt plan` or `unbolt disassemble`");
    }
}

std::vector<Pose> posesOfJson(const nlohmann::json& a, const std::string& where) {
    std::vector<Pose> out;
    if (!a.is_array()) throw InputError(where, "is not a list of poses");
    for (std::size_t i = 0; i < a.size(); ++i) out.push_back(view::poseFromArray(a[i], where + "[" + std::to_string(i) + "]"));
    return out;
}

bool isBuiltin(const std::string& name) {
    for (const auto& s : assets::builtinScenarios())
        if (s.name == name) return true;
    return false;
}

/// The clearance of a bench run's scenario, from the folder runs/<scenario>@<clearance>/<planner>/<run>.
std::optional<double> benchClearance(const fs::path& dir, const std::string& scenario) {
    for (const auto& part : fs::absolute(dir)) {
        const std::string s = part.string();
        if (s.rfind(scenario + "@", 0) == 0) {
            try {
                return std::stod(s.substr(scenario.size() + 1));
            } catch (const std::exception&) {
                return std::nullopt;
            }
        }
    }
    return std::nullopt;
}

/// The scene of a saved output: the scene options when given, else what `label` (result.json's "scenario")
/// names.
LoadedScene sceneOf(const Args& args, const std::string& label, const fs::path& dir, const std::string& file) {
    if (args.has("scenario") || args.has("assembly")) return loadScene(args);
    LoadedScene out;
    if (label.empty())
        throw InputError(file, "names no scenario", "pass --scenario NAME or --assembly DIR");
    if (isBuiltin(label)) {
        std::optional<double> clearance;
        if (args.has("clearance")) clearance = args.number("clearance", 0.0, -1e300, 1e300);
        else clearance = benchClearance(dir, label);
        out.scene = assets::makeScenario(label, clearance).scene;
        out.label = label + (clearance ? "@" + std::to_string(*clearance) : "");
        return out;
    }
    fs::path folder = label;
    if (!fs::is_directory(folder) && fs::is_directory(dir / label)) folder = dir / label;
    if (!fs::is_directory(folder)) {  // a built-in assembly of `disassemble --builtin`
        const auto& builtins = assets::builtinAssemblies();
        const bool sized = label.rfind("stack-", 0) == 0 || label.rfind("tower-", 0) == 0;
        if (sized || std::any_of(builtins.begin(), builtins.end(), [&](const auto& a) { return a.name == label; })) {
            out.scene = assets::makeAssembly(label).scene;
            out.label = label;
            return out;
        }
    }
    if (!fs::is_directory(folder))
        throw InputError(file, "names \"" + label + "\", neither a built-in scenario nor a folder found from here",
                         "pass --assembly DIR (or --scenario NAME)");
    LoadOptions options;
    options.showProgress = true;
    out.scene = loadAssembly(folder, options);
    out.label = label;
    return out;
}

view::Track movingTrack(const Scene& scene, std::vector<Pose> poses, const std::string& label) {
    view::Track t;
    t.part = 0;
    t.label = label;
    t.poses = std::move(poses);
    t.center = scene.rotationCenter();
    t.radius = scene.movingRadius();
    return t;
}

/// Result.json's fields shown in the page's panel.
nlohmann::json summaryOf(const nlohmann::json& result) {
    nlohmann::json s = nlohmann::json::object();
    for (const char* k : {"scenario", "planner", "seed", "status", "solved", "time_s", "iterations", "collision_checks",
                          "raw_path_length", "path_length", "path_states", "penetration_tolerance", "units"})
        if (result.contains(k)) s[k] = result[k];
    return s;
}

/// A `plan` output folder (result.json) or a scene plus --path: tracks, raw path, tree.
void fromPlan(const Args& args, const fs::path& dir, view::ViewInput& in, LoadedScene& loaded) {
    nlohmann::json result;
    std::vector<Pose> path;
    if (args.has("path")) {
        loaded = loadScene(args);
        const ExtractionProblem probe = makeProblem(loaded.scene, problemOptions(args, *loaded.scene));
        path = sim::readPathCsv(*args.get("path"), probe);
        in.rotation = probe.rotation;
    } else {
        const fs::path file = dir / "result.json";
        if (!fs::exists(file))
            throw InputError(dir.string(), "holds no result.json (nor sequence.json)",
                             "give the --out folder of `unbolt plan` or `unbolt disassemble`, or --path FILE with a scene");
        result = readJson(file);
        loaded = sceneOf(args, result.value("scenario", std::string()), dir, file.string());
        in.rotation = result.value("state_space", std::string("R3")) == "SE3";
        path = posesOfJson(result.value("path", nlohmann::json::array()), file.string() + ": path");
        in.summary = summaryOf(result);
        if (result.contains("min_clearance")) in.minClearance = result["min_clearance"];
        const fs::path planner = dir / "planner.json";
        if (fs::exists(planner)) {
            const nlohmann::json p = readJson(planner);
            if (p.contains("tree")) in.tree = p["tree"];
            const auto raw = posesOfJson(p.value("raw_path", nlohmann::json::array()), planner.string() + ": raw_path");
            if (raw.size() >= 2) in.rawTracks.push_back(movingTrack(*loaded.scene, raw, "raw"));
        }
    }
    in.scene = loaded.scene;
    if (path.empty()) std::fprintf(stderr, "no path in %s: the page shows the assembly only\n", dir.string().c_str());
    in.tracks.push_back(movingTrack(*loaded.scene, path, ""));
}

/// A `disassemble` output folder: sequence.json's steps, each a part leaving along its path.
void fromSequence(const Args& args, const fs::path& dir, view::ViewInput& in, LoadedScene& loaded) {
    const fs::path file = dir / "sequence.json";
    const nlohmann::json seq = readJson(file);
    std::string label = seq.value("assembly", seq.value("scenario", std::string()));
    loaded = sceneOf(args, label, dir, file.string());
    in.scene = loaded.scene;
    const nlohmann::json steps = seq.value("steps", nlohmann::json::array());
    if (!steps.is_array() || steps.empty()) throw InputError(file.string(), "has no steps", "write it with `unbolt disassemble`");
    const Scene& scene = *loaded.scene;
    in.steps = nlohmann::json::array();
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const auto& st = steps[k];
        const std::string where = file.string() + ": steps[" + std::to_string(k) + "]";
        std::size_t part = scene.parts.size();
        if (st.contains("part") && st["part"].is_number_unsigned()) part = st["part"].get<std::size_t>();
        else if (st.contains("part") && st["part"].is_string())
            for (std::size_t i = 0; i < scene.parts.size(); ++i)
                if (scene.parts[i].name == st["part"].get<std::string>()) part = i;
        if (part >= scene.parts.size()) throw InputError(where, "names no part of the assembly", "check \"part\"");
        // The part's own rotation centre: that of the scene where it is the moving part.
        Scene alone = scene;
        std::rotate(alone.parts.begin(), alone.parts.begin() + static_cast<long>(part), alone.parts.begin() + static_cast<long>(part) + 1);
        view::Track t;
        t.part = part;
        t.label = scene.parts[part].name;
        t.poses = posesOfJson(st.value("path", nlohmann::json::array()), where + ".path");
        t.center = alone.rotationCenter();
        if (st.contains("rotation_center")) t.center = view::poseFromArray(st["rotation_center"], where + ".rotation_center").translation;
        t.radius = alone.movingRadius();
        for (const auto& p : t.poses) in.rotation = in.rotation || !p.rotation.isApprox(Eigen::Quaterniond::Identity());
        in.tracks.push_back(std::move(t));
        nlohmann::json s = {{"part", scene.parts[part].name}};
        for (const char* key : {"time_s", "collision_checks"})
            if (st.contains(key)) s[key] = st[key];
        if (st.contains("blocked_by") && st["blocked_by"].is_array() && !st["blocked_by"].empty()) {
            std::string names;
            for (const auto& b : st["blocked_by"]) names += (names.empty() ? "" : ", ") + (b.is_string() ? b.get<std::string>() : b.dump());
            s["note"] = "blocked earlier by " + names;
        }
        in.steps.push_back(s);
    }
    in.summary = {{"assembly", loaded.label}, {"steps", steps.size()}};
}

}  // namespace

std::optional<std::string> takeFolderArgument(std::vector<std::string>& argv) {
    if (argv.empty() || argv[0].rfind("--", 0) == 0 || argv[0] == "-h") return std::nullopt;
    std::string folder = argv[0];
    argv.erase(argv.begin());
    return folder;
}

int runView(const std::vector<std::string>& argvIn) {
    std::vector<std::string> argv = argvIn;
    const std::optional<fs::path> dir = takeFolderArgument(argv);
    std::set<std::string> valued = kSceneOptions;
    valued.insert({"path", "out", "display-triangles"});
    std::set<std::string> flags = kSceneFlags;
    flags.insert("no-clearance");
    Args args(argv, valued, flags);
    if (args.help()) {
        std::printf(kViewHelp, kSceneHelp, view::kDisplayTriangles);
        return 0;
    }
    if (!dir && !args.has("path"))
        throw InputError("DIR", "missing", "give the --out folder of `unbolt plan` or `unbolt disassemble` (see --help)");
    if (args.has("path") && !args.has("out") && !dir)
        throw InputError("--out", "missing", "name the folder for view.html");
    if (dir && !fs::is_directory(*dir)) throw InputError(dir->string(), "is not a folder", "give an output folder of `unbolt plan`");
    const fs::path outDir = args.has("out") ? fs::path(*args.get("out")) : *dir;

    view::ViewInput in;
    in.displayTriangles = static_cast<std::size_t>(args.integer("display-triangles", static_cast<long>(view::kDisplayTriangles), 100, 100000000));
    LoadedScene loaded;
    const bool sequence = dir && !args.has("path") && fs::exists(*dir / "sequence.json") && !fs::exists(*dir / "result.json");
    if (sequence) fromSequence(args, *dir, in, loaded);
    else fromPlan(args, dir.value_or(outDir), in, loaded);
    in.title = (sequence ? "disassembly of " : "") + loaded.label;

    std::optional<ExtractionProblem> problem;
    if (!sequence && !args.flag("no-clearance") && !in.tracks.empty() && !in.tracks[0].poses.empty()) {
        std::fprintf(stderr, "sampling the clearance along the path...\n");
        problem.emplace(makeProblem(loaded.scene, problemOptions(args, *loaded.scene)));
        in.problem = &*problem;
    }
    view::ViewStats stats;
    const std::string html = view::viewHtml(in, &stats);
    const fs::path file = outDir / "view.html";
    writeFileAtomic(file, html);
    for (const auto& n : stats.notes) std::printf("note         %s\n", n.c_str());
    std::printf("view         %zu of %zu triangles shown, %zu clearance samples, meshes %.3g MB of %.3g MB\n",
                stats.trianglesShown, stats.trianglesTotal, stats.clearanceSamples, stats.meshBytes / 1e6, stats.bytes / 1e6);
    std::printf("wrote        %s\n", file.string().c_str());
    return 0;
}

}  // namespace unbolt::cli
