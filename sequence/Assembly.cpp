#include "sequence/Assembly.h"

#include <algorithm>
#include <cmath>

#include "core/Errors.h"
#include "core/MeshIO.h"

namespace unbolt::sequence {

namespace fs = std::filesystem;

MultiPartAssembly prepareAssembly(std::shared_ptr<const Scene> scene, std::optional<double> tolerance, bool rotation,
                                  std::string label) {
    if (!scene) throw InputError("assembly", "no scene given");
    const std::string where = label.empty() ? scene->name : label;
    if (scene->parts.size() < 2)
        throw InputError(where, "has " + std::to_string(scene->parts.size()) + " part: nothing to take apart",
                         "a whole disassembly needs at least two parts (0.obj, 1.obj, ...)");
    MultiPartAssembly a;
    a.scene = scene;
    a.label = where;
    a.rotation = rotation;
    a.fixed.assign(scene->parts.size(), false);
    for (const auto& name : scene->fixedParts) {
        auto it = std::find_if(scene->parts.begin(), scene->parts.end(), [&](const Part& p) { return p.name == name; });
        if (it == scene->parts.end()) {
            std::string names;
            for (const auto& p : scene->parts) names += (names.empty() ? "" : ", ") + p.name;
            throw InputError(where, "\"fixed\" names " + name + ", which is not a part", "parts: " + names);
        }
        a.fixed[static_cast<std::size_t>(it - scene->parts.begin())] = true;
    }
    if (std::all_of(a.fixed.begin(), a.fixed.end(), [](bool f) { return f; }))
        throw InputError(where, "every part is fixed: nothing can come out", "leave some parts out of \"fixed\"");
    a.scale = scene->scale();
    double tol = 1e-3 * a.scale;
    if (scene->derivedTolerance) tol = *scene->derivedTolerance;
    if (scene->penetrationTolerance) tol = *scene->penetrationTolerance;
    if (tolerance) {
        if (!(*tolerance > 0) || !std::isfinite(*tolerance))
            throw InputError("--penetration-tolerance", "must be a positive number, got " + std::to_string(*tolerance),
                             "pass a value > 0 in scene units");
        tol = *tolerance;
    }
    a.tolerance = tol;
    for (const Part& part : scene->parts) {
        Scene alone;
        alone.parts = {part};
        a.boxes.push_back(part.bounds());
        a.centers.push_back(alone.rotationCenter());
        a.radii.push_back(alone.movingRadius());
        a.thinnest.push_back(alone.thinnestPiece());
    }
    return a;
}

MultiPartAssembly loadMultiPartAssembly(const fs::path& folder, const LoadOptions& options, bool rotation) {
    std::error_code ec;
    if (fs::is_directory(folder, ec)) {
        std::size_t meshes = 0;
        std::string only;
        for (const auto& entry : fs::directory_iterator(folder)) {
            const std::string stem = entry.path().stem().string();
            if (entry.is_regular_file() && !stem.empty() && stem.find_first_not_of("0123456789") == std::string::npos &&
                isMeshFileExtension(entry.path().extension().string())) {
                ++meshes;
                only = entry.path().filename().string();
            }
        }
        if (meshes == 1)
            throw InputError(folder.string(), "holds one part only (" + only + "): nothing to take apart",
                             "a whole disassembly needs the parts 0.<ext>, 1.<ext>, ... of an assembly");
    }
    LoadOptions load = options;
    std::shared_ptr<Scene> scene = loadAssembly(folder, load);
    return prepareAssembly(scene, options.penetrationTolerance, rotation, folder.string());
}

std::shared_ptr<Scene> subScene(const Scene& all, std::size_t moving, const std::vector<std::size_t>& others) {
    auto scene = std::make_shared<Scene>();
    scene->name = all.name + "/" + all.parts.at(moving).name;
    scene->units = all.units;
    scene->rotationAllowed = all.rotationAllowed;
    scene->penetrationTolerance = all.penetrationTolerance;
    scene->derivedTolerance = all.derivedTolerance;
    scene->toleranceRule = all.toleranceRule;
    scene->parts.reserve(others.size() + 1);
    scene->parts.push_back(all.parts[moving]);
    for (std::size_t i : others)
        if (i != moving) scene->parts.push_back(all.parts.at(i));
    return scene;
}

}  // namespace unbolt::sequence
