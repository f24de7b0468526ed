#pragma once
// The command line's OMPL.app parts: --problem FILE.cfg, plan --insert, plan --export-omplapp, export --omplapp,
// reading .path files, bench --problems DIR.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/AssemblyFolder.h"
#include "core/Problem.h"
#include "ompl/base/Planner.h"

namespace unbolt::cli {

class Args;

/// Loads an OMPL.app .cfg, its [planner] names mapped to the registry's planners; warns (stderr) of the names
/// unbolt has no planner for.
std::shared_ptr<Scene> loadProblemFile(const std::string& file, const LoadOptions& options);

/// plan --insert on a built-in: the scene with the start at the extracted pose (the end of the scenario's
/// reference path) and the goal the assembled pose. InputError without --scenario.
std::shared_ptr<const Scene> insertionScene(const Args& args, const std::shared_ptr<const Scene>& scene);

/// The planner that plans `problem` (a goal pose) for plan --insert: `planner` itself (--insert-direction
/// forward), or planning from the goal back to the start and reversing the path (reverse, the default).
ompl::base::PlannerPtr insertionPlanner(const Args& args, ompl::base::PlannerPtr planner);

/// Reads a path file for replay and render: OMPL.app's .path (by extension) in the scene's OMPL.app frame;
/// std::nullopt for any other extension (the caller reads its own formats).
std::optional<std::vector<Pose>> readOmplAppPathFile(const std::string& file, const Scene& scene, bool rotation);

/// Writes the path as OMPL.app's .path (plan --export-omplapp FILE).
void writeOmplAppPathFile(const std::string& file, const std::vector<Pose>& path, const Scene& scene);

/// Lines for `info` on a .cfg problem: its planners (mapped, unmapped), the keys read but not used, the frame.
std::string describeOmplApp(const Scene& scene);

/// The .cfg files of a folder (sorted), for bench --problems DIR; InputError when there are none.
std::vector<std::string> problemFiles(const std::string& folder);

}  // namespace unbolt::cli
