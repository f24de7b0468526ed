#pragma once
// The Assemble-Them-All folder layout: 0.<ext> moves, 1.<ext>, 2.<ext>, ... are fixed, all in
// assembled pose, optional scenario.json.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>
#include <memory>
#include <optional>

#include "core/Decomposition.h"
#include "core/Scene.h"

namespace unbolt {

struct LoadOptions {
    DecompositionSettings decomposition;
    /// Cache decompositions in <folder>/.unbolt-cache (falls back to no cache when not writable).
    bool cacheNextToMesh = true;
    /// The penetration tolerance the plan will use, when the user gives one (--penetration-tolerance): the
    /// decompositions are checked with it. Unset: scenario.json's, else the derived rule (ToleranceRule.h).
    std::optional<double> penetrationTolerance;
    /// A progress line on stderr (stage and triangle count) once the load takes longer than 2 s.
    bool showProgress = false;
};

/// Loads an assembly folder (or, given a .cfg file, OMPL.app's problem: loadOmplAppProblem in OmplAppProblem.h). Throws InputError (naming the file and what to do) for a missing folder,
/// a missing or ambiguous part, an unreadable, empty, non-finite or open mesh, a bad scenario.json, or a
/// decomposition that makes the start collide although the triangle meshes do not. Every stage is timed
/// (Scene::loadStages, and a debug log line each); the derived tolerance and the pieces are cached in
/// <folder>/.unbolt-cache, keyed by the meshes' hashes and the settings.
std::shared_ptr<Scene> loadAssembly(const std::filesystem::path& folder, const LoadOptions& options = {});

/// The loading stages of loadAssembly once the files are known: reads and repairs each file into a part (`files`
/// in order, the first moving), lets `place` move a part's meshes (called right after reading, e.g. to put an
/// OMPL.app robot at its start pose), derives the tolerance unless the scene has one, builds and checks the convex
/// pieces (cached in `cacheDir` when not empty), validates the scene. Appends to scene.parts and loadStages.
void loadParts(Scene& scene, const std::vector<std::filesystem::path>& files, const LoadOptions& options,
               const std::filesystem::path& cacheDir, const std::function<void(std::size_t, Part&)>& place = {});

/// <folder>/.unbolt-cache when `wanted` and writable (created), else empty (no cache).
std::filesystem::path cacheFolderFor(const std::filesystem::path& folder, bool wanted);

/// Throws InputError naming `where` when the scene's goal pose (if any) makes the moving part penetrate the fixed
/// parts beyond the scene's tolerance (its own, else the derived one, else 1e-3 L).
void checkGoalPose(const Scene& scene, const std::string& where);

/// Writes a scene in the folder layout: one OBJ per part (each convex piece its own object, so loading
/// it back gives the same pieces) and scenario.json. Creates the folder.
void exportAssembly(const Scene& scene, const std::filesystem::path& folder);
/// The scenario.json of an exported folder: name, units, the moving part's file, rotation, penetration tolerance.
void writeScenarioFile(const Scene& scene, const std::filesystem::path& folder, const std::string& movingFile);

/// Parses scenario.json text into `scene` (name, units, moving, rotation, penetration_tolerance, fixed,
/// description, goal: {"position": [x, y, z], "orientation": [qx, qy, qz, qw], "tolerance": T}). Unknown keys and wrong types throw InputError naming `where`. Returns the "moving" file
/// name if given (empty otherwise).
std::string applyScenarioJson(const std::string& text, const std::string& where, Scene& scene);

}  // namespace unbolt
