#pragma once
// --scenario NAME [--clearance C] | --assembly DIR: where a command's scene comes from.
#include <memory>
#include <set>
#include <string>

#include "core/Problem.h"
#include "tools/unbolt/Args.h"

namespace unbolt::cli {

/// Options every scene-taking command accepts.
extern const std::set<std::string> kSceneOptions;
extern const std::set<std::string> kSceneFlags;
/// The --help lines for them.
extern const char* kSceneHelp;

struct LoadedScene {
    std::shared_ptr<const Scene> scene;
    std::string label;  ///< scenario name or folder
};

/// Loads the scene the arguments name; InputError when neither or both sources are given.
LoadedScene loadScene(const Args& args);
/// Problem options from --rotation, --penetration-tolerance, --adaptive-tolerance.
ProblemOptions problemOptions(const Args& args, const Scene& scene);
/// The reference path (poses) of the built-in scenario --scenario NAME [--clearance C]; InputError without
/// --scenario.
std::vector<Pose> referencePoses(const Args& args);

}  // namespace unbolt::cli
