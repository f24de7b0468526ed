// unbolt render: headless OSMesa renders of the start and end states (and frames along a path), PNG, and
// the extraction as an animated GIF or MP4.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "assets/Scenarios.h"
#include "core/Errors.h"
#include "tools/render/SceneImages.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/ImageOptions.h"
#include "tools/unbolt/OmplAppCli.h"
#include "tools/unbolt/SceneSource.h"

namespace unbolt::cli {

namespace {

const char* kRenderHelp =
    "usage: unbolt render (--scenario NAME | --assembly DIR) [--path FILE] --out DIR [options]\n\n"
    "Renders the assembly headlessly (OSMesa: no display, no GPU) to DIR/start.png and, when a path moves\n"
    "the part, DIR/end.png (its last pose): moving part orange, fixed parts translucent blue/green/...,\n"
    "seen across the extraction direction. A built-in scenario without --path uses its reference path.\n"
    "One fixed camera frames the parts over the whole path, so every image shows the fixed parts alike.\n\n"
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
    const render::ImageSettings settings = imageSettings(args);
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
    if (!args.has("path") && args.has("scenario")) path = referencePoses(args);
    const auto files = render::renderPathImages(*loaded.scene, path, *outDir, settings);
    for (const auto& f : files) std::printf("wrote        %s\n", f.c_str());
    removeStaleImages(*outDir, files);
    if (files.size() == 1)
        std::printf("note         no path moves the part: only the start state (pass --path path.csv for the end)\n");
    return 0;
}

}  // namespace unbolt::cli
