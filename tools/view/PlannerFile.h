#pragma once
// planner.json, next to a plan's result.json: what the planner explored (its tree, sampled down to a size a page
// draws at once) and the raw path it returned before simplification. `unbolt view` draws both.
#include <nlohmann/json.hpp>
#include <ompl/base/PlannerData.h>

#include <cstddef>
#include <string>
#include <vector>

#include "core/Problem.h"

namespace unbolt::view {

/// Default edge budget of the sampled tree.
constexpr std::size_t kTreeEdges = 1500;

/// {"tree": {"vertices": [[x, y, z], ...] (translations of the poses), "edges": [[a, b], ...] (indices into
/// vertices), "vertices_total", "edges_total", "sampled": true when edges were left out}, "raw_path": [pose, ...]}.
/// The tree keeps every k-th edge of the planner data (k = ceil(edges / maxEdges)) and the vertices those edges
/// use; a tree without edges keeps every k-th vertex. Poses as in result.json ([x, y, z] or with qx qy qz qw).
nlohmann::json plannerJson(const ompl::base::PlannerData& data, const ExtractionProblem& problem,
                           const std::vector<Pose>& rawPath, std::size_t maxEdges = kTreeEdges);

/// Writes plannerJson(...) to `file` atomically.
void writePlannerFile(const std::string& file, const ompl::base::PlannerData& data, const ExtractionProblem& problem,
                      const std::vector<Pose>& rawPath, std::size_t maxEdges = kTreeEdges);

/// Pose as result.json writes it: [x, y, z] or [x, y, z, qx, qy, qz, qw].
nlohmann::json poseArray(const Pose& pose, bool rotation);
/// The inverse; InputError naming `where` for a wrong length or a non-number.
Pose poseFromArray(const nlohmann::json& a, const std::string& where);

}  // namespace unbolt::view
