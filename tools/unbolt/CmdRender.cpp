// unbolt render: headless OSMesa renders of the start and end states (and frames along a path), PNG, and
// the extraction as an animated GIF or MP4.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "assets/Scenarios.h"
#include "core/Errors.h"
#include "tools/render/SceneImages.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/CmdRenderCaption.h"
#include "tools/unbolt/ImageOptions.h"
#include "tools/unbolt/OmplAppCli.h"
#include "tools/unbolt/SceneSource.h"

namespace unbolt::cli {

namespace {

const char* kRenderHelp =
    "usage: unbolt render (--scenario NAME | --assembly DIR | --problem FILE.cfg) [--path FILE] --out DIR [options]\n\n"
    "Renders the assembly headlessly (OSMesa: no display, no GPU) to DIR/start.png and, when a path moves\n"
    "the part, DIR/end.png (its last pose, moved on along its exit until clear of the fixed parts' box; the\n"
    "caption says how far): moving part orange, fixed parts translucent blue/green/... with their edges,\n"
    "seen across the extraction direction. A built-in scenario without --path uses its reference path.\n"
    "One fixed camera frames the parts over the whole path, so every image shows the fixed parts alike.\n"
    "The caption names the scene, and the planner, time and path clearance of the plan the path comes from\n"
    "(a result.json, or the one beside a path.csv).\n\n"
    "  --scenario NAME              a built-in scenario (see `unbolt scenarios`)\n"
    "  --clearance MM               its clearance (default: the scenario's)\n"
    "  --assembly DIR               an Assemble-Them-All folder (0.obj moves, 1.obj ... fixed)\n"
    "  --hacd-concavity F           HACD concavity for non-convex meshes (0.002)\n"
    "  --problem FILE.cfg           an OMPL.app problem\n"
    "  --path FILE                  path.csv (x,y,z[,qx,qy,qz,qw]) or result.json of `unbolt plan`, or OMPL.app's\n"
    "                               FILE.path (x y z qx qy qz qw per line, its robot frame); 7 columns (SE(3))\n"
    "                               need a scene that allows rotation or --rotation, as for `replay`\n"
    "  --rotation                   the path is an SE(3) one planned with `plan --rotation`\n"
    "%s"
    "  --out DIR                    output folder (created); start.png, end.png or frame_NNN.png an earlier run left\n"
    "                               there and this one does not rewrite are removed (said on stderr)\n";

/// The poses of a path file and whether it holds orientations (7 values per state).
struct PathFile {
    std::vector<Pose> poses;
    bool rotation = false;
};

PathFile readPathCsv(const std::string& file, std::istream& in) {
    PathFile out;
    std::vector<Pose>& path = out.poses;
    std::string line;
    std::size_t lineNo = 0, columns = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty()) continue;
        if (lineNo == 1 && line.find_first_of("xyz") != std::string::npos) {
            columns = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
            continue;
        }
        std::vector<double> v;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) {
            char* end = nullptr;
            const double x = std::strtod(cell.c_str(), &end);
            if (cell.empty() || *end != '\0')
                throw InputError(file + ":" + std::to_string(lineNo), "not a number: \"" + cell + "\"",
                                 "expected x,y,z or x,y,z,qx,qy,qz,qw per line");
            v.push_back(x);
        }
        if ((v.size() != 3 && v.size() != 7) || (columns && v.size() != columns))
            throw InputError(file + ":" + std::to_string(lineNo), std::to_string(v.size()) + " values",
                             "expected x,y,z or x,y,z,qx,qy,qz,qw per line");
        Pose p;
        p.translation = Eigen::Vector3d(v[0], v[1], v[2]);
        if (v.size() == 7) p.rotation = Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized();
        out.rotation = out.rotation || v.size() == 7;
        path.push_back(p);
    }
    return out;
}

PathFile readPath(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw InputError("--path " + file, "cannot open the file", "pass a path.csv or result.json");
    if (file.size() >= 5 && file.substr(file.size() - 5) == ".json") {
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(in);
        } catch (const std::exception& e) {
            throw InputError("--path " + file, std::string("is not valid JSON: ") + e.what());
        }
        if (!j.contains("path") || !j["path"].is_array())
            throw InputError("--path " + file, "has no \"path\" list", "pass the result.json of `unbolt plan`");
        PathFile out;
        std::vector<Pose>& path = out.poses;
        for (const auto& s : j["path"]) {
            if (!s.is_array() || (s.size() != 3 && s.size() != 7))
                throw InputError("--path " + file, "a path state is not [x, y, z] or [x, y, z, qx, qy, qz, qw]");
            Pose p;
            p.translation = Eigen::Vector3d(s[0].get<double>(), s[1].get<double>(), s[2].get<double>());
            if (s.size() == 7)
                p.rotation = Eigen::Quaterniond(s[6].get<double>(), s[3].get<double>(), s[4].get<double>(),
                                                s[5].get<double>())
                                 .normalized();
            out.rotation = out.rotation || s.size() == 7;
            path.push_back(p);
        }
        return out;
    }
    return readPathCsv("--path " + file, in);
}

/// The result.json of the plan a path file comes from: the file itself (.json), or result.json beside a
/// path.csv with as many states; null when there is none.
nlohmann::json planResultOf(const std::string& file, std::size_t states) {
    namespace fs = std::filesystem;
    const fs::path path(file);
    const fs::path json = path.extension() == ".json" ? path : path.parent_path() / "result.json";
    std::ifstream in(json);
    if (!in) return nullptr;
    const nlohmann::json result = nlohmann::json::parse(in, nullptr, false);
    if (result.is_discarded() || !result.is_object() || result.value("path_states", std::size_t{0}) != states)
        return nullptr;
    return result;
}

}  // namespace

int runRender(const std::vector<std::string>& argv) {
    std::set<std::string> valued = kImageOptions;
    valued.insert({"scenario", "assembly", "problem", "clearance", "hacd-concavity", "path", "out"});
    std::set<std::string> flags = kImageFlags;
    flags.insert("rotation");
    Args args(argv, valued, flags);
    if (args.help()) {
        std::printf(kRenderHelp, kImageHelp);
        return 0;
    }
    const auto outDir = args.get("out");
    if (!outDir) throw InputError("--out", "missing", "name the folder for the PNG files");
    render::ImageSettings settings = imageSettings(args);
    const LoadedScene loaded = loadScene(args);
    PathFile given;
    if (const auto file = args.get("path")) {
        if (auto omplapp = readOmplAppPathFile(*file, *loaded.scene, true))
            given.poses = *omplapp;  // OMPL.app's frame, converted to the scene's poses
        else
            given = readPath(*file);
    }
    std::vector<Pose> path = given.poses;
    if (given.rotation && !args.flag("rotation") && !loaded.scene->rotationAllowed)
        throw InputError("--path " + *args.get("path"),
                         "holds SE(3) states (x,y,z,qx,qy,qz,qw), the scene is translation-only (R^3, x,y,z)",
                         "render an R^3 path, or pass --rotation for an SE(3) one");
    nlohmann::json result;  // the plan the path comes from, for the caption
    if (const auto file = args.get("path")) result = planResultOf(*file, path.size());
    if (!args.has("path") && args.has("scenario")) path = referencePoses(args);
    if (!args.flag("no-caption")) {
        settings.caption = renderCaption(args, loaded, result.is_null() ? nullptr : &result);
        if (!args.has("path") && args.has("scenario")) settings.caption.back() += ", its reference path";
    }
    const auto files = render::renderPathImages(*loaded.scene, path, *outDir, settings);
    for (const auto& f : files) std::printf("wrote        %s\n", f.c_str());
    removeStaleImages(*outDir, files);
    if (files.size() == 1)
        std::printf("note         no path moves the part: only the start state (pass --path path.csv for the end)\n");
    return 0;
}

}  // namespace unbolt::cli
