#pragma once
// One plan, start to finish: plan -> re-validate -> simplify -> clearance -> replay -> result.json. `unbolt plan`
// (and so every run of `unbolt bench` and Python's plan()) is this function plus its arguments and its summary.
#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/PathQuality.h"
#include "core/Problem.h"
#include "registry/PlannerParams.h"
#include "sim/Replay.h"

namespace unbolt::cli {

/// What to plan with and what to do with the path.
struct PlanRequest {
    std::string planner = "mabrrt";  ///< a registered planner
    PlannerParams params;            ///< --param NAME=VALUE, set after the registry configured the planner
    long seed = 1;                   ///< recorded only: OMPL's seed is set before the problem is built
    double timeLimit = 30.0;         ///< seconds of planning
    long maxChecks = 0;              ///< also stop planning (and simplifying) after this many checks; 0: no limit
    bool trace = false;              ///< mabrrt: record the bandit's trace (PlanOutcome::traceCsv)
    bool simplify = true;
    double simplifyTime = 0.0;       ///< seconds of simplification
    bool smooth = false;             ///< B-spline smoothing after the simplification
    bool replay = false;             ///< replay the final path in the Bullet simulation
    /// Wraps the registry's planner before it plans (plan --insert: ReversedPlanner); empty: the planner itself.
    std::function<ompl::base::PlannerPtr(const ompl::base::PlannerPtr&)> wrapPlanner;
};

/// What a plan gives: result.json, the final path and the facts of the summary.
struct PlanOutcome {
    nlohmann::json result;   ///< result.json (docs/design.md lists its fields)
    std::vector<Pose> path;  ///< the final path: simplified if that was kept, else the planner's
    bool solved = false;     ///< the path passed the final check on the pieces and on the triangles
    std::optional<ClearanceResult> clearance;  ///< of a solved path
    std::optional<sim::ReplayResult> replay;   ///< with request.replay and a path
    std::string traceCsv;                      ///< with request.trace and a MabRrt
    nlohmann::json plannerData;  ///< the sampled tree and the raw path (planner.json, read by `unbolt view`)
    /// What result["iterations"] counts: MAB-RRT's loop iterations (true), else the tree's vertices.
    bool loopIterations = false;
};

/// Plans `problem` (the scene `label` names; OMPL seeded before it was built) as `request` says, re-validates the
/// path on the convex pieces and the triangles, simplifies it (kept only if it passes the same check and is no
/// longer), measures its clearance and replays it. InputError for an unknown planner or a bad --param.
PlanOutcome runPipeline(const ExtractionProblem& problem, const std::string& label, const PlanRequest& request);

}  // namespace unbolt::cli
