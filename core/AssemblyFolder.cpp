#include "core/AssemblyFolder.h"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/CollisionChecker.h"
#include "core/Errors.h"
#include "core/Fnv1a.h"
#include "core/LoadProgress.h"
#include "core/OmplAppProblem.h"
#include "core/MeshIO.h"
#include "core/ToleranceRule.h"
#include "core/TriangleChecker.h"

namespace unbolt {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
/// "goal": {"position": [x, y, z], "orientation": [qx, qy, qz, qw], "tolerance": T} (orientation and tolerance
/// optional), relative to the assembled pose as every pose of unbolt.
GoalPose goalPoseJson(const json& g, const std::string& where) {
    const std::string todo =
        "write \"goal\": {\"position\": [x, y, z], \"orientation\": [qx, qy, qz, qw], \"tolerance\": T}";
    for (const auto& [key, value] : g.items())
        if (key != "position" && key != "orientation" && key != "tolerance")
            throw InputError(where, "unknown key \"goal\".\"" + key + "\"", todo);
    const auto numbers = [&](const char* key, std::size_t n) {
        if (!g.contains(key)) throw InputError(where, std::string("\"goal\" has no \"") + key + "\"", todo);
        const json& a = g[key];
        if (!a.is_array() || a.size() != n)
            throw InputError(where, std::string("\"goal\".\"") + key + "\" must be a list of " + std::to_string(n) +
                                        " numbers, got " + a.dump(), todo);
        std::vector<double> v;
        for (const auto& x : a) {
            if (!x.is_number() || !std::isfinite(x.get<double>()))
                throw InputError(where, std::string("\"goal\".\"") + key + "\" holds " + x.dump() +
                                            ", not a finite number", todo);
            v.push_back(x.get<double>());
        }
        return v;
    };
    GoalPose goal;
    const auto p = numbers("position", 3);
    goal.pose.translation = {p[0], p[1], p[2]};
    if (g.contains("orientation")) {
        const auto q = numbers("orientation", 4);
        const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
        if (std::abs(quat.norm() - 1.0) > 1e-3)
            throw InputError(where, "\"goal\".\"orientation\" has norm " + std::to_string(quat.norm()) + ", not 1",
                             "write a unit quaternion [qx, qy, qz, qw]");
        goal.pose.rotation = quat.normalized();
    }
    if (g.contains("tolerance")) {
        if (!g["tolerance"].is_number() || !(g["tolerance"].get<double>() >= 0))
            throw InputError(where, "\"goal\".\"tolerance\" must be a number >= 0, got " + g["tolerance"].dump(),
                             "omit it for OMPL's default (machine epsilon), or give a distance >= 0");
        goal.tolerance = g["tolerance"].get<double>();
    }
    return goal;
}
}  // namespace

std::string applyScenarioJson(const std::string& text, const std::string& where, Scene& scene) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for a number beyond double (1e400)
        throw InputError(where, std::string("is not valid JSON: ") + e.what(), "fix the syntax");
    }
    if (!doc.is_object()) throw InputError(where, "must hold a JSON object", "write {\"units\": \"mm\", ...}");
    static const std::map<std::string, json::value_t> known = {
        {"name", json::value_t::string},     {"units", json::value_t::string},
        {"moving", json::value_t::string},   {"rotation", json::value_t::boolean},
        {"description", json::value_t::string}, {"penetration_tolerance", json::value_t::number_float},
        {"fixed", json::value_t::array}, {"goal", json::value_t::object}};
    std::string moving;
    for (const auto& [key, value] : doc.items()) {
        auto it = known.find(key);
        if (it == known.end()) {
            std::string names;
            for (const auto& [k, t] : known) names += (names.empty() ? "" : ", ") + k;
            throw InputError(where, "unknown key \"" + key + "\"", "known keys: " + names);
        }
        const bool numberWanted = it->second == json::value_t::number_float;
        const bool ok = numberWanted ? value.is_number() : value.type() == it->second;
        if (!ok) {
            const char* wanted = numberWanted                               ? "a number"
                                 : it->second == json::value_t::boolean ? "true or false"
                                 : it->second == json::value_t::array   ? "a list of part file names"
                                 : it->second == json::value_t::object  ? "an object"
                                                                        : "a string";
            throw InputError(where, "key \"" + key + "\" must be " + wanted + ", got " + value.dump());
        }
    }
    if (doc.contains("name")) scene.name = doc["name"].get<std::string>();
    if (doc.contains("units")) scene.units = doc["units"].get<std::string>();
    if (doc.contains("rotation")) scene.rotationAllowed = doc["rotation"].get<bool>();
    if (doc.contains("moving")) moving = doc["moving"].get<std::string>();
    if (doc.contains("fixed")) {
        scene.fixedParts.clear();
        for (const auto& name : doc["fixed"]) {
            if (!name.is_string())
                throw InputError(where, "\"fixed\" must list part file names, got " + name.dump(),
                                 "write \"fixed\": [\"0.obj\"]");
            scene.fixedParts.push_back(name.get<std::string>());
        }
    }
    if (doc.contains("goal")) scene.goal = goalPoseJson(doc["goal"], where);
    if (doc.contains("penetration_tolerance")) {
        const double tol = doc["penetration_tolerance"].get<double>();
        if (!(tol > 0) || !std::isfinite(tol))
            throw InputError(where, "penetration_tolerance must be > 0, got " + doc["penetration_tolerance"].dump(),
                             "use a small positive length in the scene's units, or remove the key");
        scene.penetrationTolerance = tol;
    }
    return moving;
}

namespace {

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string(), "cannot open for reading", "check permissions");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Numbered mesh files of the folder: index -> path. Two files with one index are an error.
std::map<int, fs::path> numberedMeshes(const fs::path& folder) {
    std::map<int, fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (!entry.is_regular_file()) continue;
        const std::string stem = entry.path().stem().string();
        if (stem.empty() || stem.find_first_not_of("0123456789") != std::string::npos) continue;
        if (!isMeshFileExtension(entry.path().extension().string())) continue;
        if (stem.size() > 6)
            throw InputError(entry.path().string(), "part number " + stem + " is too large",
                             "number the parts 0, 1, 2, ... without gaps");
        const int index = std::stoi(stem);
        auto [it, inserted] = files.emplace(index, entry.path());
        if (!inserted)
            throw InputError(folder.string(),
                             "two files for part " + stem + ": " + it->second.filename().string() + " and " +
                                 entry.path().filename().string(),
                             "keep one file per part number");
    }
    return files;
}

/// Reads and repairs one part's mesh objects (no pieces yet). An object that repeats an earlier one of the
/// same file (a double-sided export written as two objects) is dropped and counted.
Part loadPartMesh(const fs::path& file) {
    Part part;
    part.name = file.filename().string();
    part.source = file.string();
    std::vector<std::vector<std::array<double, 9>>> seen;
    for (const Mesh& raw : loadMeshObjects(file)) {
        MeshRepair repair;
        Mesh object = prepareMeshObject(raw, part.source, &repair);
        // Canonical face set (each face's corners sorted, faces sorted) to spot an object repeated in the
        // other winding.
        std::vector<std::array<double, 9>> faces;
        faces.reserve(object.triangles.size());
        for (const auto& t : object.triangles) {
            std::array<Eigen::Vector3d, 3> c{object.vertices[t[0]], object.vertices[t[1]], object.vertices[t[2]]};
            std::sort(c.begin(), c.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
                return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
            });
            faces.push_back({c[0].x(), c[0].y(), c[0].z(), c[1].x(), c[1].y(), c[1].z(), c[2].x(), c[2].y(), c[2].z()});
        }
        std::sort(faces.begin(), faces.end());
        const bool repeated = std::find(seen.begin(), seen.end(), faces) != seen.end();
        if (repeated) {
            repair.duplicateFaces += object.triangles.size();
            repair.closedComponents = repair.openComponents = repair.openEdges = 0;  // dropped: not in the part
            part.report.repair.add(repair);
            continue;
        }
        seen.push_back(std::move(faces));
        part.report.repair.add(repair);
        part.objects.push_back(object);
        part.mesh.append(object);
    }
    return part;
}

/// Convex pieces of every object of the part, checked with `tolerance`; the time spent goes to `stages`.
void buildPieces(Part& part, const LoadOptions& options, const fs::path& cacheDir, double tolerance,
                 std::vector<LoadStage>& stages) {
    DecompositionSettings settings = options.decomposition;
    settings.cacheDir = cacheDir;
    settings.tolerance = tolerance;
    double hacd = 0.0, check = 0.0;
    for (const Mesh& object : part.objects) {
        PieceSet set = convexPieces(object, settings);
        hacd += set.hacdSeconds;
        check += set.checkSeconds;
        part.decomposed = part.decomposed || set.decomposed;
        part.pieces.insert(part.pieces.end(), set.pieces.begin(), set.pieces.end());
        part.report.exactPieces += set.exactPieces;
        part.report.hacdPieces += set.hacdPieces;
        part.report.surfacePieces += set.surfacePieces;
        part.report.rejectedDecompositions += set.rejected;
        part.report.skippedDecompositions += set.skippedHacd;
        for (auto& note : set.notes) part.report.notes.push_back(std::move(note));
    }
    if (hacd > 0) stages.push_back({"hacd " + part.name, hacd, part.mesh.triangles.size()});
    if (check > 0) stages.push_back({"verify " + part.name, check, part.mesh.triangles.size()});
    if (part.report.repair.openComponents > 0)  // the same count as `info`'s repair line
        spdlog::warn("{}: {}", part.source, part.report.repair.openComponentsText());
    for (const auto& note : part.report.notes)
        if (note.find("failed the check") != std::string::npos) spdlog::warn("{}: {}", part.source, note);
}

/// The derived tolerance, from `cacheDir` when an earlier load of the same meshes computed it.
DerivedTolerance cachedDerivedTolerance(const Scene& scene, const fs::path& cacheDir) {
    Fnv1a h;
    const std::string rule = "tolerance-rule-2";  // bump when deriveTolerance changes
    h.mix(rule.data(), rule.size());
    for (const auto& part : scene.parts) {
        const std::uint64_t m = part.mesh.hash();
        h.mix(&m, sizeof m);
    }
    std::ostringstream name;
    name << "tolerance-" << std::hex << std::setw(16) << std::setfill('0') << h.value << ".txt";
    const fs::path file = cacheDir / name.str();
    if (!cacheDir.empty()) {
        std::ifstream in(file);
        DerivedTolerance cached;
        std::string key;
        if (in && std::getline(in, key) && key == rule && in >> cached.tolerance >> cached.clearance &&
            std::getline(in >> std::ws, cached.rule) && cached.tolerance > 0)
            return cached;
    }
    const DerivedTolerance derived = deriveTolerance(scene);
    if (!cacheDir.empty()) {
        std::ostringstream out;
        out << std::setprecision(17) << rule << "\n" << derived.tolerance << " " << derived.clearance << "\n"
            << derived.rule << "\n";
        try {
            writeFileAtomic(file, out.str());
        } catch (const InputError&) {
            // A read-only cache folder only costs time on the next load.
        }
    }
    return derived;
}

fs::path usableCacheDir(const fs::path& folder, bool wanted) {
    if (!wanted) return {};
    const fs::path dir = folder / ".unbolt-cache";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || ::access(dir.c_str(), W_OK) != 0) return {};
    return dir;
}

/// A safety net behind the decomposition check: pieces penetrating at the assembled pose while the
/// triangle meshes do not cross there is an error naming the decomposed parts.
void checkDecomposition(const Scene& scene, double tol) {
    bool anyDecomposed = false;
    for (const auto& p : scene.parts) anyDecomposed = anyDecomposed || p.decomposed;
    if (!anyDecomposed) return;
    auto shared = std::make_shared<Scene>(scene);
    CollisionChecker checker(shared, tol);
    const double pieceDepth = checker.penetrationDepth(Pose{});
    if (pieceDepth <= tol) return;
    TriangleChecker triangles(shared, tol);
    if (triangles.penetrationDepth(Pose{}) > tol) return;  // the meshes themselves overlap: reported later
    std::string names;
    for (const auto& p : scene.parts)
        if (p.decomposed) names += (names.empty() ? "" : ", ") + p.source;
    std::ostringstream what;
    what << "the convex decomposition closes a gap: its pieces penetrate " << pieceDepth
         << " at the assembled pose although the triangle meshes do not (decomposed: " << names << ")";
    throw InputError(names, what.str(),
                     "lower the HACD concavity (--hacd-concavity), or supply the part as convex pieces "
                     "(one OBJ object per piece)");
}

}  // namespace

fs::path cacheFolderFor(const fs::path& folder, bool wanted) { return usableCacheDir(folder, wanted); }

void loadParts(Scene& scene, const std::vector<fs::path>& order, const LoadOptions& options, const fs::path& cacheDir,
               const std::function<void(std::size_t, Part&)>& place) {
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    LoadProgress progress(options.showProgress);
    std::vector<LoadStage>& stages = scene.loadStages;
    auto timed = [&](const std::string& name, std::size_t triangles, auto&& work) {
        progress.stage(name, triangles);
        const auto t0 = Clock::now();
        work();
        stages.push_back({name, since(t0), triangles});
        spdlog::debug("{} ({} triangles) in {:.3f} s", name, triangles, stages.back().seconds);
    };
    for (const auto& path : order) {
        timed("read and repair " + path.filename().string(), 0, [&] {
            scene.parts.push_back(loadPartMesh(path));
            if (place) place(scene.parts.size() - 1, scene.parts.back());
        });
        stages.back().triangles = scene.parts.back().mesh.triangles.size();
    }
    std::size_t allTriangles = 0;
    for (const auto& part : scene.parts) allTriangles += part.mesh.triangles.size();
    // The tolerance the plan will use: the user's, else scenario.json's, else derived from the triangles.
    if (!scene.penetrationTolerance) {
        timed("tolerance", allTriangles, [&] {
            const DerivedTolerance derived = cachedDerivedTolerance(scene, cacheDir);
            scene.derivedTolerance = derived.tolerance;
            scene.toleranceRule = derived.rule;
        });
    }
    const double tol = options.penetrationTolerance.value_or(
        scene.penetrationTolerance.value_or(scene.derivedTolerance.value_or(1e-3 * scene.scale())));
    spdlog::debug("tolerance {}", tol);
    for (auto& part : scene.parts) {
        std::vector<LoadStage> inner;
        timed("pieces " + part.name, part.mesh.triangles.size(),
              [&] { buildPieces(part, options, cacheDir, tol, inner); });
        for (const auto& st : inner) spdlog::debug("  {} in {:.3f} s", st.name, st.seconds);
        stages.insert(stages.end(), inner.begin(), inner.end());
    }
    scene.validate();
    timed("decomposition safety check", allTriangles, [&] { checkDecomposition(scene, tol); });
}

void checkGoalPose(const Scene& scene, const std::string& where) {
    if (!scene.goal) return;
    auto shared = std::make_shared<Scene>(scene);
    const double tol = scene.penetrationTolerance.value_or(scene.derivedTolerance.value_or(1e-3 * scene.scale()));
    const double depth = CollisionChecker(shared, tol).penetrationDepth(scene.goal->pose);
    if (depth > tol) {
        std::ostringstream what;
        what << "the moving part penetrates the fixed parts by " << depth << " at the goal pose (tolerance " << tol
             << ")";
        throw InputError(where, what.str(), "move the goal pose to where the part is free");
    }
}

std::shared_ptr<Scene> loadAssembly(const fs::path& folder, const LoadOptions& options) {
    const std::string where = folder.string();
    std::error_code ec;
    if (folder.extension() == ".cfg" && fs::is_regular_file(folder, ec)) return loadOmplAppProblem(folder, options);
    if (!fs::exists(folder, ec)) throw InputError(where, "assembly folder does not exist", "check the path");
    if (!fs::is_directory(folder, ec))
        throw InputError(where, "is not a folder", "pass the folder holding 0.obj and 1.obj");
    auto scene = std::make_shared<Scene>();
    scene->units = "units";  // mesh files carry no unit: only scenario.json's "units" names one
    scene->name = fs::absolute(folder).lexically_normal().filename().string();
    if (scene->name.empty()) scene->name = fs::absolute(folder).lexically_normal().parent_path().filename().string();
    std::string movingName;
    const fs::path jsonFile = folder / "scenario.json";
    if (fs::exists(jsonFile, ec)) movingName = applyScenarioJson(readText(jsonFile), jsonFile.string(), *scene);

    std::map<int, fs::path> files = numberedMeshes(folder);
    if (files.empty())
        throw InputError(where, "holds no part meshes (expected 0.obj moving, 1.obj fixed, ...)",
                         "put the parts in assembled pose as 0.<ext>, 1.<ext>, ... (any format assimp reads)");
    int expected = 0;
    for (const auto& [index, path] : files) {
        if (index != expected)
            throw InputError(where, "part " + std::to_string(expected) + " is missing (found " +
                                        path.filename().string() + ")",
                             "number the parts 0, 1, 2, ... without gaps");
        ++expected;
    }
    if (files.size() < 2)
        throw InputError(where, "has no fixed part (only " + files.begin()->second.filename().string() + ")",
                         "add 1.obj, the part the moving one is extracted from");

    std::vector<fs::path> order;
    for (const auto& [index, path] : files) order.push_back(path);
    if (!movingName.empty()) {
        auto it = std::find_if(order.begin(), order.end(), [&](const fs::path& p) { return p.filename() == movingName; });
        if (it == order.end())
            throw InputError(jsonFile.string(), "\"moving\" names " + movingName + ", which is not a part file here",
                             "name one of the numbered mesh files");
        std::rotate(order.begin(), it, it + 1);
    }
    for (const auto& name : scene->fixedParts)
        if (std::none_of(order.begin(), order.end(), [&](const fs::path& p) { return p.filename() == name; }))
            throw InputError(jsonFile.string(), "\"fixed\" names " + name + ", which is not a part file here",
                             "name numbered mesh files of the folder, e.g. \"fixed\": [\"0.obj\"]");
    loadParts(*scene, order, options, usableCacheDir(folder, options.cacheNextToMesh));
    checkGoalPose(*scene, jsonFile.string() + " \"goal\"");
    return scene;
}

void exportAssembly(const Scene& scene, const fs::path& folder) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw InputError(folder.string(), "cannot create folder: " + ec.message());
    for (std::size_t i = 0; i < scene.parts.size(); ++i) {
        std::vector<Mesh> objects;
        for (const auto& piece : scene.parts[i].pieces) objects.push_back(piece.toMesh());
        writeObj(objects, folder / (std::to_string(i) + ".obj"));
    }
    writeScenarioFile(scene, folder, "0.obj");
}

void writeScenarioFile(const Scene& scene, const fs::path& folder, const std::string& movingFile) {
    json doc;
    doc["name"] = scene.name;
    doc["units"] = scene.units;
    doc["moving"] = movingFile;
    doc["rotation"] = scene.rotationAllowed;
    if (scene.penetrationTolerance) doc["penetration_tolerance"] = *scene.penetrationTolerance;
    if (!scene.fixedParts.empty()) {  // by the exported file names: part i is written as i.obj
        doc["fixed"] = json::array();
        for (const auto& name : scene.fixedParts)
            for (std::size_t i = 0; i < scene.parts.size(); ++i)
                if (scene.parts[i].name == name) doc["fixed"].push_back(std::to_string(i) + ".obj");
    }
    if (scene.goal) {
        const Pose& g = scene.goal->pose;
        doc["goal"] = {{"position", {g.translation.x(), g.translation.y(), g.translation.z()}},
                       {"orientation", {g.rotation.x(), g.rotation.y(), g.rotation.z(), g.rotation.w()}},
                       {"tolerance", scene.goal->tolerance}};
    }
    writeFileAtomic(folder / "scenario.json", doc.dump(2) + "\n");
}

}  // namespace unbolt
