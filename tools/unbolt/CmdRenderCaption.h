#pragma once
// The caption of the images `unbolt render` and `unbolt plan --render` write.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tools/unbolt/Args.h"
#include "tools/unbolt/SceneSource.h"

namespace unbolt::cli {

/// The caption's lines: the scene (a built-in's name and clearance, --clearance or its default; else the folder
/// or problem), then with a plan's result.json (`result`, null: none) its planner, verdict and planning time and
/// the path's smallest clearance.
std::vector<std::string> renderCaption(const Args& args, const LoadedScene& loaded, const nlohmann::json* result);

}  // namespace unbolt::cli
