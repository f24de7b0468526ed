#include "tools/unbolt/PlanPipeline.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <thread>
#include <tuple>

#include "baselines/PhysicsPlanner.h"
#include "core/Errors.h"
#include "core/PathCheck.h"
#include "planners/MabRrt.h"
#include "planners/TreeFingerprint.h"
#include "registry/PlannerRegistry.h"
#include "tools/unbolt/PlanPipelineWarnings.h"
#include "tools/unbolt/ReplayReport.h"
#include "tools/view/PlannerFile.h"
#include "unbolt/Version.h"

namespace unbolt::cli {

namespace {

nlohmann::json poseJson(const Pose& p, bool rotation) {
    nlohmann::json a = {p.translation.x(), p.translation.y(), p.translation.z()};
    if (rotation)
        for (double v : {p.rotation.x(), p.rotation.y(), p.rotation.z(), p.rotation.w()}) a.push_back(v);
    return a;
}

double lengthOf(const std::vector<Pose>& path) { return translationLength(path); }

/// The final check of a path: on the convex pieces (the planner's model) and on the original triangles.
struct FinalCheck {
    PathCheckResult pieces, triangles;
    double seconds = 0.0;
    bool piecesPass() const { return pieces.valid && pieces.endsInGoal; }
    bool passes() const { return piecesPass() && triangles.valid && triangles.endsInGoal; }
};

/// A progress line on stderr while a check runs past 2 s (then every 10 s): what it checks and for how long.
class SlowCheckNotice {
public:
    explicit SlowCheckNotice(std::size_t states) : thread_([this, states] { watch(states); }) {}
    SlowCheckNotice(const SlowCheckNotice&) = delete;
    SlowCheckNotice& operator=(const SlowCheckNotice&) = delete;
    ~SlowCheckNotice() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            done_ = true;
        }
        wake_.notify_one();
        thread_.join();
    }
    /// What is being checked now, for the next line.
    void stage(const char* what) {
        std::lock_guard<std::mutex> lock(mutex_);
        stage_ = what;
    }

private:
    void watch(std::size_t states) {
        const auto t0 = std::chrono::steady_clock::now();
        std::unique_lock<std::mutex> lock(mutex_);
        auto next = t0 + std::chrono::seconds(2);
        while (!wake_.wait_until(lock, next, [this] { return done_; })) {
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::fprintf(stderr, "re-validating the path (%zu states) on the %s... %.0f s\n", states, stage_, s);
            next += std::chrono::seconds(10);
        }
    }
    std::mutex mutex_;
    std::condition_variable wake_;
    bool done_ = false;
    const char* stage_ = "convex pieces";
    std::thread thread_;  // last: started once the members it reads exist
};

/// THE final check of a path, raw or simplified: a path is reported solved only if it passes this.
FinalCheck finalCheck(const ExtractionProblem& problem, const std::vector<Pose>& path) {
    const auto t0 = std::chrono::steady_clock::now();
    FinalCheck check;
    SlowCheckNotice notice(path.size());
    check.pieces = checkPath(problem, path);
    notice.stage("original triangles");
    check.triangles = checkPathOnTriangles(problem, path);
    check.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return check;
}

nlohmann::json checkJson(const PathCheckResult& check, const char* geometry) {
    return {{"geometry", geometry},
            {"valid", check.valid},
            {"max_depth", check.maxDepth},
            {"ends_in_goal", check.endsInGoal},
            {"poses_checked", check.posesChecked},
            {"first_invalid_segment", check.firstInvalidSegment}};
}

void writeChecks(const FinalCheck& check, nlohmann::json& j) {
    j["path_check"] = checkJson(check.pieces, "convex pieces");
    j["triangle_check"] = checkJson(check.triangles, "original triangle meshes");
}

/// The planner as the registry builds it for `problem`, with the request's parameters set on it.
ompl::base::PlannerPtr makePlanner(const ExtractionProblem& problem, const PlanRequest& request) {
    PlannerContext context{problem.si, problem.scale, &problem, request.timeLimit};
    ompl::base::PlannerPtr planner = plannerRegistry().create(request.planner, context);
    setPlannerParams(*planner, request.planner, request.params);
    return request.wrapPlanner ? request.wrapPlanner(planner) : planner;
}

/// The time limit, or it and the check budget: collision checks since `from`, or simulation steps of a physics
/// planner.
ompl::base::PlannerTerminationCondition planningStop(const ExtractionProblem& problem, const PlanRequest& request,
                                                     const baselines::PhysicsPlanner* physics, std::uint64_t from) {
    ompl::base::PlannerTerminationCondition ptc = ompl::base::timedPlannerTerminationCondition(request.timeLimit);
    if (request.maxChecks <= 0) return ptc;
    const auto budget = static_cast<std::uint64_t>(request.maxChecks);
    const auto* checker = problem.checker.get();
    return ompl::base::plannerOrTerminationCondition(ptc, ompl::base::PlannerTerminationCondition([=] {
        return (physics ? physics->simulationSteps() : checker->queryCount() - from) >= budget;
    }));
}

/// What the planning gives the later stages.
struct Planned {
    std::vector<Pose> path;  ///< the planner's exact solution, or its approximate one (not solved), or empty
    std::optional<ompl::geometric::PathGeometric> raw;
    std::string status;
    bool solved = false;
    double seconds = 0.0;
    std::size_t iterations = 0;
};

/// Runs the planner under its stop condition (a check budget counts from `checksBefore`); writes the tree, the
/// simulation steps and the trace.
Planned solve(const ExtractionProblem& problem, const std::string& label, const PlanRequest& request,
              const ompl::base::PlannerPtr& planner, std::uint64_t checksBefore, PlanOutcome& out) {
    Planned p;
    auto* mab = dynamic_cast<planners::MabRrt*>(planner.get());
    if (mab && request.trace) mab->setTrace(true);
    planner->setProblemDefinition(problem.pdef);
    try {
        planner->setup();
    } catch (const ompl::Exception& e) {
        if (request.params.empty()) throw;
        throw InputError("--param", e.what(), "check the values given with --param");
    }
    std::fprintf(stderr, "planning %s with %s for up to %.3g s (seed %ld)...\n", label.c_str(),
                 request.planner.c_str(), request.timeLimit, request.seed);
    auto* physics = dynamic_cast<baselines::PhysicsPlanner*>(planner.get());
    const ompl::base::PlannerTerminationCondition ptc = planningStop(problem, request, physics, checksBefore);
    const auto t0 = std::chrono::steady_clock::now();
    problem.setStop([&ptc] { return ptc(); });  // also polled inside every motion check
    const ompl::base::PlannerStatus st = planner->solve(ptc);
    problem.setStop({});
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    p.status = st == ompl::base::PlannerStatus::ABORT ? "Abort" : st.asString();  // asString() says "Unknown status"
    if (st == ompl::base::PlannerStatus::CRASH && physics)  // say why (the simulation blew up)
        p.status = physics->simulationStatus();
    if (physics) out.result["simulation_steps"] = physics->simulationSteps();
    ompl::base::PlannerData data(problem.si);
    planner->getPlannerData(data);
    p.iterations = mab ? mab->iterations() : data.numVertices();
    out.loopIterations = mab != nullptr;
    out.result["tree"] = {{"vertices", data.numVertices()},
                          {"edges", data.numEdges()},
                          {"fingerprint", planners::treeFingerprint(data, problem.si->getStateSpace())}};
    if (st == ompl::base::PlannerStatus::EXACT_SOLUTION) {
        auto geometric = problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        p.path = posesOf(problem, geometric->getStates());
        p.raw.emplace(*geometric);
        p.solved = true;
    } else if (st == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION && problem.pdef->getSolutionPath()) {
        // Kept and written (path.csv, result.json's path) for a look at how far it got; never solved.
        auto* approximate = problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        p.path = posesOf(problem, approximate->getStates());
        out.result["approximate_goal_distance"] = problem.pdef->getSolutionDifference();
    }
    out.plannerData = view::plannerJson(data, problem, p.path);
    if (mab && request.trace) {
        std::ostringstream csv;
        mab->trace().writeCsv(csv);
        out.traceCsv = csv.str();
    }
    return p;
}

/// Collision queries of a simplification: the goal cut's (the problem's checker) and the shortcuts'.
std::uint64_t simplifyQueries(const ExtractionProblem& problem, const SceneMotionValidator& shortcuts) {
    return problem.checker->queryCount() + shortcuts.checker().queryCount();
}

/// The raw path, its check and why, when the simplified one is not kept.
std::pair<std::vector<Pose>, FinalCheck> keepRaw(const std::vector<Pose>& rawPoses, const FinalCheck& rawCheck,
                                                 double seconds, const std::string& reason, nlohmann::json& j) {
    j["kept"] = "raw";
    j["reason"] = reason;
    FinalCheck kept = rawCheck;
    kept.seconds = seconds;
    return {rawPoses, kept};
}

/// Simplifies a raw path that passed the final check (its shortcuts under shortcutValidator, whose queries count in
/// the simplification's); keeps the simplified one only if it passes it too and is no longer. Writes
/// result["simplification"]; returns the path to keep and its check.
std::pair<std::vector<Pose>, FinalCheck> simplifyChecked(const ExtractionProblem& problem, const PlanRequest& request,
                                                         const ompl::geometric::PathGeometric& raw,
                                                         const std::vector<Pose>& rawPoses, const FinalCheck& rawCheck,
                                                         nlohmann::json& result) {
    std::fprintf(stderr, "simplifying the path (%zu states, up to %.3g s)...\n", rawPoses.size(), request.simplifyTime);
    SimplifyOptions options;
    options.timeLimit = request.simplifyTime;
    options.smooth = request.smooth;
    const std::shared_ptr<SceneMotionValidator> shortcuts = shortcutValidator(problem);
    options.validator = shortcuts;
    const std::uint64_t checks0 = simplifyQueries(problem, *shortcuts);
    if (request.maxChecks > 0) {  // reproducible under any load, like the planning
        const auto budget = static_cast<std::uint64_t>(request.maxChecks);
        const ExtractionProblem* p = &problem;
        const SceneMotionValidator* v = shortcuts.get();
        options.stop = [=] { return simplifyQueries(*p, *v) - checks0 >= budget; };
    }
    ompl::geometric::PathGeometric path(raw);
    const SimplifyStats stats = simplifyPath(problem.si, problem.pdef->getGoal(), path, options);
    std::vector<Pose> poses = posesOf(problem, path.getStates());
    nlohmann::json& j = result["simplification"];
    j = {{"time_s", stats.seconds},   {"budget_s", options.timeLimit}, {"rounds", stats.rounds},
         {"stopped_by", stats.stoppedBy}, {"cut_at_goal", stats.truncated},
         {"collision_checks", simplifyQueries(problem, *shortcuts) - checks0},
         {"length", lengthOf(poses)},  {"states", poses.size()}};
    FinalCheck check = finalCheck(problem, poses);
    check.seconds += rawCheck.seconds;  // validate_s covers both final checks
    writeChecks(check, j);
    if (!check.passes()) {
        const PathCheckResult& failed = check.piecesPass() ? check.triangles : check.pieces;
        return keepRaw(rawPoses, rawCheck, check.seconds,
                       failed.valid ? "the simplified path does not end in the goal"
                                    : std::string("the simplified path failed the final check on the ") +
                                          (check.piecesPass() ? "triangles" : "pieces") + " at segment " +
                                          std::to_string(failed.firstInvalidSegment),
                       j);
    }
    if (lengthOf(poses) > lengthOf(rawPoses))
        return keepRaw(rawPoses, rawCheck, check.seconds, "the simplified path is longer (in translation)", j);
    j["kept"] = "simplified";
    return {std::move(poses), check};
}

/// Re-validates the planner's path (a solved run whose path fails is not solved), simplifies it and measures the
/// clearance of the path kept: result's path_check, triangle_check, simplification, validate_s, min_clearance,
/// penetration (and its warning in warnings).
void validateAndSimplify(const ExtractionProblem& problem, const PlanRequest& request, const Planned& planned,
                         std::string& status, PlanOutcome& out) {
    nlohmann::json& result = out.result;
    result["validate_s"] = 0.0;
    if (out.path.empty()) return;
    FinalCheck check = finalCheck(problem, out.path);
    if (out.solved && !check.piecesPass()) {
        out.solved = false;
        status = "path-failed-revalidation";
    } else if (out.solved && !check.passes()) {
        out.solved = false;  // the pieces let it through, the triangles the user gave do not
        status = "path-failed-triangle-check";
    }
    if (!request.simplify)
        result["simplification"] = {{"kept", "raw"}, {"reason", "--no-simplify"}};
    else if (out.solved && planned.raw && out.path.size() >= 2)  // even 2 states: the end may be cut at the goal
        std::tie(out.path, check) = simplifyChecked(problem, request, *planned.raw, out.path, check, result);
    else
        result["simplification"] = {{"kept", "raw"},
                                    {"reason", out.solved ? "nothing to simplify (one state)" : "not solved"}};
    writeChecks(check, result);
    result["validate_s"] = check.seconds;
    if (!out.solved) return;
    out.clearance = minimumClearance(problem, out.path);
    const ClearanceResult& c = *out.clearance;
    result["min_clearance"] = {{"distance", c.minimum},  {"segment", c.segment},
                               {"t", c.t},               {"pose", poseJson(c.pose, problem.rotation)},
                               {"poses_sampled", c.posesSampled}, {"at_least", c.bounded}};
    writePenetration(problem, out.path, result);
}

/// result.json's description of the problem and the request.
nlohmann::json problemJson(const ExtractionProblem& problem, const std::string& label, const PlanRequest& request) {
    nlohmann::json result;
    result["version"] = UNBOLT_VERSION;
    result["planner"] = request.planner;
    result["params"] = request.params;
    result["scenario"] = label;
    result["seed"] = request.seed;
    result["state_space"] = problem.rotation ? "SE3" : "R3";
    const Eigen::Vector3d c = problem.scene->rotationCenter();  // what path.csv's rotations turn about
    result["rotation_center"] = {c.x(), c.y(), c.z()};
    result["units"] = problem.scene->units;
    result["penetration_tolerance"] = problem.tolerance;
    result["start_depth"] = problem.startDepth;
    if (request.maxChecks > 0) result["max_checks"] = request.maxChecks;
    return result;
}

}  // namespace

PlanOutcome runPipeline(const ExtractionProblem& problem, const std::string& label, const PlanRequest& request) {
    PlanOutcome out;
    out.result = problemJson(problem, label, request);
    const std::uint64_t checksBefore = problem.checker->queryCount();
    const bool plans = problem.startStatus == StartStatus::Valid;
    // Made without planning too when there are parameters: they are checked whatever the start.
    const ompl::base::PlannerPtr planner = plans || !request.params.empty() ? makePlanner(problem, request) : nullptr;
    Planned planned;
    if (problem.startStatus == StartStatus::Penetrating) {
        planned.status = "invalid-start";
    } else if (problem.startStatus == StartStatus::AlreadySeparated) {
        planned.status = "already-separated";
        planned.solved = true;
        planned.path.push_back(problem.start);
    } else {
        planned = solve(problem, label, request, planner, checksBefore, out);
    }
    nlohmann::json& result = out.result;
    result["iterations"] = planned.iterations;
    result["time_s"] = planned.seconds;
    result["collision_checks"] = problem.checker->queryCount() - checksBefore;
    result["raw_path_length"] = lengthOf(planned.path);
    result["raw_path_states"] = planned.path.size();
    out.path = planned.path;
    out.solved = planned.solved;
    std::string status = planned.status;
    validateAndSimplify(problem, request, planned, status, out);
    if (request.replay && !out.path.empty()) {
        std::fprintf(stderr, "replaying the path in the simulation...\n");
        sim::ReplayOptions replayOptions;
        replayOptions.progress = replayProgress();
        out.replay = sim::replayPath(problem, out.path, replayOptions);
        result["replay"] = replayJson(*out.replay, problem.rotation);
    }
    result["solved"] = out.solved;
    result["status"] = status;
    result["path_length"] = lengthOf(out.path);
    result["path_states"] = out.path.size();
    result["path"] = nlohmann::json::array();
    for (const auto& p : out.path) result["path"].push_back(poseJson(p, problem.rotation));
    return out;
}

}  // namespace unbolt::cli
