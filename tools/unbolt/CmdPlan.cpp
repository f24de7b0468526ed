#include <nlohmann/json.hpp>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>
#include <tuple>

#include "baselines/PhysicsPlanner.h"
#include "baselines/PlannerRegistry.h"
#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "core/Fnv1a.h"
#include "core/PathCheck.h"
#include "core/PathQuality.h"
#include "planners/MabRrt.h"
#include "sim/Replay.h"
#include "tools/render/SceneImages.h"
#include "sim/PathFile.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/ImageOptions.h"
#include "tools/unbolt/ReplayReport.h"
#include "tools/unbolt/OmplAppCli.h"
#include "tools/unbolt/SceneSource.h"
#include "unbolt/Version.h"

namespace unbolt::cli {

namespace {

const char* kPlanHelp =
    "usage: unbolt plan (--scenario NAME | --assembly DIR | --problem FILE.cfg) --out DIR [options]\n\n"
    "Plans the extraction of the moving part, then re-validates the path in steps of the penetration tolerance\n"
    "twice: on the convex pieces (the planner's collision model) and on the ORIGINAL triangle meshes; the run\n"
    "counts as solved only when both hold and the path ends disassembled. Writes DIR/result.json and\n"
    "DIR/path.csv and prints a summary. Exit 0 solved, 1 not solved, 2 bad input.\n\n"
    "%s"
    "  --planner NAME               planner (default mabrrt; `unbolt scenarios --planners` lists them)\n"
    "  --time-limit S               seconds (default 30)\n"
    "  --max-checks N               also stop after N collision checks (simulation steps for bk-rrt and bfs):\n"
    "                               a run ended by it is reproducible whatever the machine's speed (default: no limit)\n"
    "  --seed N                     random seed (default 1); the same seed reproduces the run\n"
    "  --trace                      mabrrt only: write DIR/trace.csv (arm, reward, UCB scores per iteration)\n"
    "  --render                     also write DIR/start.png and DIR/end.png (headless OSMesa renders;\n"
    "                               --animate implies it), with these options of `unbolt render`:\n"
    "%s"
    "  --replay                     replay the path in the Bullet simulation; verdict in result.json \"replay\"\n"
    "  --simplify-time S            budget of the path simplification (OMPL's PathSimplifier: reduce vertices,\n"
    "                               shortcut, collapse close vertices, under the sound motion validator; with\n"
    "                               --max-checks it also stops after that many collision checks)\n"
    "                               (default %g x --time-limit); the simplified path is kept only if it passes\n"
    "                               the same final check as the raw one; time_s stays the planning time\n"
    "  --no-simplify                keep the planner's raw path\n"
    "  --smooth                     also smooth the simplified path with B-splines (adds states)\n"
    "  --export-trajectory FILE     write FILE (CSV): t, pose (x y z [qx qy qz qw]) and velocity (vx vy vz\n"
    "                               [wx wy wz rad/s]) along the final path at constant speed\n"
    "  --speed V                    trajectory speed, scene units/s: no point of the part moves faster\n"
    "                               (default %g L per second)\n"
    "  --trajectory-step D          trajectory rows at most D apart (default %g L)\n"
    "  --insert                     built-ins: plan the insertion, from the extracted pose (the end of the\n"
    "                               reference path) into the assembled pose (a goal pose, --goal-tolerance)\n"
    "  --insert-direction D         reverse (default: plan out of the assembly, then run the path backwards) or\n"
    "                               forward (from the extracted pose toward the goal pose)\n"
    "  --export-omplapp FILE.path   also write the final path as OMPL.app's .path (x y z qx qy qz qw per line, in\n"
    "                               its robot frame: OMPL.app's GUI plays it back on the export --omplapp files)\n"
    "  --out DIR                    output folder (created)\n";

nlohmann::json poseJson(const Pose& p, bool rotation) {
    nlohmann::json a = {p.translation.x(), p.translation.y(), p.translation.z()};
    if (rotation)
        for (double v : {p.rotation.x(), p.rotation.y(), p.rotation.z(), p.rotation.w()}) a.push_back(v);
    return a;
}

/// FNV-1a over the planner data: every vertex's state (in order) and every edge. Two runs with equal
/// fingerprints grew the same tree; the determinism tests compare them across runs and --jobs values.
std::string treeFingerprint(const ompl::base::PlannerData& data, const ompl::base::StateSpacePtr& space) {
    Fnv1a h;
    std::vector<double> reals;
    std::vector<unsigned int> edges;
    for (unsigned int v = 0; v < data.numVertices(); ++v) {
        space->copyToReals(reals, data.getVertex(v).getState());
        h.mix(reals.data(), reals.size() * sizeof(double));
        data.getEdges(v, edges);
        std::sort(edges.begin(), edges.end());
        const std::uint64_t count = edges.size();
        h.mix(&count, sizeof count);
        h.mix(edges.data(), edges.size() * sizeof(unsigned int));
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.value));
    return hex;
}

double lengthOf(const std::vector<Pose>& path) { return translationLength(path); }

/// The final check of a path: on the convex pieces (the planner's model) and on the original triangles.
struct FinalCheck {
    PathCheckResult pieces, triangles;
    double seconds = 0.0;
    bool piecesPass() const { return pieces.valid && pieces.endsInGoal; }
    bool passes() const { return piecesPass() && triangles.valid && triangles.endsInGoal; }
};

/// THE final check of a path, raw or simplified: a path is reported solved only if it passes this.
FinalCheck finalCheck(const ExtractionProblem& problem, const std::vector<Pose>& path) {
    const auto t0 = std::chrono::steady_clock::now();
    FinalCheck check;
    check.pieces = checkPath(problem, path);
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

/// Collision queries of a simplification: the goal cut's (the problem's checker) and the shortcuts'.
std::uint64_t simplifyQueries(const ExtractionProblem& problem, const SceneMotionValidator& shortcuts) {
    return problem.checker->queryCount() + shortcuts.checker().queryCount();
}

/// Simplifies a raw path that passed the final check (`shortcuts`: options.validator, see shortcutValidator,
/// whose queries count in the simplification's); keeps the simplified one only if it passes it too and is no
/// longer. Writes result["simplification"]; returns the path to keep and its check.
std::pair<std::vector<Pose>, FinalCheck> simplifyChecked(const ExtractionProblem& problem,
                                                         const ompl::geometric::PathGeometric& raw,
                                                         const std::vector<Pose>& rawPoses, const FinalCheck& rawCheck,
                                                         const SimplifyOptions& options,
                                                         const SceneMotionValidator& shortcuts, nlohmann::json& result) {
    ompl::geometric::PathGeometric path(raw);
    const std::uint64_t checks0 = simplifyQueries(problem, shortcuts);
    const SimplifyStats stats = simplifyPath(problem.si, problem.pdef->getGoal(), path, options);
    std::vector<Pose> poses = posesOf(problem, path.getStates());
    nlohmann::json& j = result["simplification"];
    j = {{"time_s", stats.seconds},   {"budget_s", options.timeLimit}, {"rounds", stats.rounds},
         {"stopped_by", stats.stoppedBy}, {"cut_at_goal", stats.truncated},
         {"collision_checks", simplifyQueries(problem, shortcuts) - checks0},
         {"length", lengthOf(poses)},  {"states", poses.size()}};
    FinalCheck check = finalCheck(problem, poses);
    check.seconds += rawCheck.seconds;  // validate_s covers both final checks
    writeChecks(check, j);
    if (!check.passes()) {
        const PathCheckResult& failed = check.piecesPass() ? check.triangles : check.pieces;
        j["kept"] = "raw";
        j["reason"] = failed.valid ? "the simplified path does not end in the goal"
                                   : std::string("the simplified path failed the final check on the ") +
                                         (check.piecesPass() ? "triangles" : "pieces") + " at segment " +
                                         std::to_string(failed.firstInvalidSegment);
        FinalCheck kept = rawCheck;
        kept.seconds = check.seconds;
        return {rawPoses, kept};
    }
    if (lengthOf(poses) > lengthOf(rawPoses)) {
        j["kept"] = "raw";
        j["reason"] = "the simplified path is longer (in translation)";
        FinalCheck kept = rawCheck;
        kept.seconds = check.seconds;
        return {rawPoses, kept};
    }
    j["kept"] = "simplified";
    return {std::move(poses), check};
}

}  // namespace

int runPlan(const std::vector<std::string>& argv) {
    std::set<std::string> valued = kSceneOptions;
    valued.insert({"planner", "time-limit", "max-checks", "seed", "out", "simplify-time", "export-trajectory", "speed",
                   "trajectory-step", "export-omplapp", "insert-direction"});
    valued.insert(kImageOptions.begin(), kImageOptions.end());
    std::set<std::string> flags = kSceneFlags;
    flags.insert("trace");
    flags.insert("render");
    flags.insert(kImageFlags.begin(), kImageFlags.end());
    flags.insert("replay");
    flags.insert("no-simplify");
    flags.insert("smooth");
    flags.insert("insert");
    Args args(argv, valued, flags);
    if (args.help()) {
        std::printf(kPlanHelp, kSceneHelp, kImageHelp, kSimplifyTimeFraction, kTrajectorySpeedFraction,
                    kTrajectoryStepFraction);
        return 0;
    }
    const auto outDir = args.get("out");
    if (!outDir) throw InputError("--out", "missing", "name the folder for result.json and path.csv");
    const std::string plannerName = args.get("planner", "mabrrt");
    const double timeLimit = args.number("time-limit", 30.0, 1e-3, 1e7);
    const long seed = args.integer("seed", 1, 0, 4294967295L);
    const long maxChecks = args.integer("max-checks", 0, 1, std::numeric_limits<long>::max());  // 0: not given
    const bool simplify = !args.flag("no-simplify");
    if (!simplify && (args.has("simplify-time") || args.flag("smooth")))
        throw InputError(args.has("smooth") ? "--smooth" : "--simplify-time", "does not go with --no-simplify",
                         "drop one of them");
    const double simplifyTime = args.number("simplify-time", kSimplifyTimeFraction * timeLimit, 0.0, 1e7);
    const auto trajectoryFile = args.get("export-trajectory");
    for (const char* o : {"speed", "trajectory-step"})
        if (args.has(o) && !trajectoryFile)
            throw InputError(std::string("--") + o, "goes with --export-trajectory", "add --export-trajectory FILE.csv");
    if (!plannerRegistry().find(plannerName)) plannerRegistry().create(plannerName, {});  // throws, naming the known
    render::ImageSettings images = imageSettings(args);  // before planning: --animate's format, ffmpeg
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));

    LoadedScene loaded = loadScene(args);
    if (args.flag("insert")) loaded.scene = insertionScene(args, loaded.scene);  // from extracted to assembled
    const ExtractionProblem problem = makeProblem(loaded.scene, problemOptions(args, *loaded.scene));
    const double tiny = std::numeric_limits<double>::min();
    const double speed = args.number("speed", kTrajectorySpeedFraction * problem.scale, tiny, 1e300);
    const double trajectoryStep = args.number("trajectory-step", kTrajectoryStepFraction * problem.scale, tiny, 1e300);

    nlohmann::json result;
    result["version"] = UNBOLT_VERSION;
    result["planner"] = plannerName;
    result["scenario"] = loaded.label;
    result["seed"] = seed;
    result["state_space"] = problem.rotation ? "SE3" : "R3";
    {
        const Eigen::Vector3d c = loaded.scene->rotationCenter();  // what path.csv's rotations turn about
        result["rotation_center"] = {c.x(), c.y(), c.z()};
    }
    result["units"] = loaded.scene->units;
    result["penetration_tolerance"] = problem.tolerance;
    result["start_depth"] = problem.startDepth;

    std::vector<Pose> path;
    std::optional<ompl::geometric::PathGeometric> rawPath;
    std::string status;
    bool solved = false;
    double seconds = 0.0;
    std::size_t iterations = 0;
    const std::uint64_t checksBefore = problem.checker->queryCount();
    if (problem.startStatus == StartStatus::Penetrating) {
        status = "invalid-start";
    } else if (problem.startStatus == StartStatus::AlreadySeparated) {
        status = "already-separated";
        solved = true;
        path.push_back(problem.start);
    } else {
        PlannerContext context{problem.si, problem.scale, &problem};
        ompl::base::PlannerPtr planner = plannerRegistry().create(plannerName, context);
        if (args.flag("insert")) planner = insertionPlanner(args, planner, problem);
        auto* mab = dynamic_cast<planners::MabRrt*>(planner.get());
        if (mab && args.flag("trace")) mab->setTrace(true);
        planner->setProblemDefinition(problem.pdef);
        planner->setup();
        std::fprintf(stderr, "planning %s with %s for up to %.3g s (seed %ld)...\n", loaded.label.c_str(),
                     plannerName.c_str(), timeLimit, seed);
        auto* physics = dynamic_cast<baselines::PhysicsPlanner*>(planner.get());
        ompl::base::PlannerTerminationCondition ptc = ompl::base::timedPlannerTerminationCondition(timeLimit);
        if (maxChecks > 0) {
            const auto budget = static_cast<std::uint64_t>(maxChecks);
            const auto* checker = problem.checker.get();
            ptc = ompl::base::plannerOrTerminationCondition(
                ptc, ompl::base::PlannerTerminationCondition([=] {
                    return (physics ? physics->simulationSteps() : checker->queryCount() - checksBefore) >= budget;
                }));
        }
        const auto t0 = std::chrono::steady_clock::now();
        problem.setStop([&ptc] { return ptc(); });  // also polled inside every motion check
        const ompl::base::PlannerStatus st = planner->solve(ptc);
        problem.setStop({});
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        status = st.asString();
        if (st == ompl::base::PlannerStatus::CRASH && physics)  // say why (the simulation blew up)
            status = physics->simulationStatus();
        if (physics) result["simulation_steps"] = physics->simulationSteps();
        ompl::base::PlannerData data(problem.si);
        planner->getPlannerData(data);
        iterations = mab ? mab->iterations() : data.numVertices();
        result["tree"] = {{"vertices", data.numVertices()},
                          {"edges", data.numEdges()},
                          {"fingerprint", treeFingerprint(data, problem.si->getStateSpace())}};
        if (st == ompl::base::PlannerStatus::EXACT_SOLUTION) {
            auto geometric = problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            path = posesOf(problem, geometric->getStates());
            rawPath.emplace(*geometric);
            solved = true;
        }
        if (mab && args.flag("trace")) {  // written like every other output: whole or not at all
            std::ostringstream csv;
            mab->trace().writeCsv(csv);
            writeFileAtomic(*outDir + "/trace.csv", csv.str());
        }
    }
    if (maxChecks > 0) result["max_checks"] = maxChecks;
    result["iterations"] = iterations;
    result["time_s"] = seconds;
    result["collision_checks"] = problem.checker->queryCount() - checksBefore;
    result["raw_path_length"] = lengthOf(path);
    result["raw_path_states"] = path.size();
    std::optional<ClearanceResult> clearance;
    double validateSeconds = 0.0;
    if (!path.empty()) {
        FinalCheck check = finalCheck(problem, path);
        if (solved && !check.piecesPass()) {
            solved = false;
            status = "path-failed-revalidation";
        } else if (solved && !check.passes()) {
            solved = false;  // the pieces let it through, the triangles the user gave do not
            status = "path-failed-triangle-check";
        }
        if (!simplify) {
            result["simplification"] = {{"kept", "raw"}, {"reason", "--no-simplify"}};
        } else if (solved && rawPath && path.size() >= 2) {  // even 2 states: the end may be cut at the goal
            std::fprintf(stderr, "simplifying the path (%zu states, up to %.3g s)...\n", path.size(), simplifyTime);
            SimplifyOptions options;
            options.timeLimit = simplifyTime;
            options.smooth = args.flag("smooth");
            const std::shared_ptr<SceneMotionValidator> shortcuts = shortcutValidator(problem);
            options.validator = shortcuts;
            if (maxChecks > 0) {  // reproducible under any load, like the planning
                const std::uint64_t from = simplifyQueries(problem, *shortcuts), budget = static_cast<std::uint64_t>(maxChecks);
                const ExtractionProblem* p = &problem;
                const SceneMotionValidator* v = shortcuts.get();
                options.stop = [=] { return simplifyQueries(*p, *v) - from >= budget; };
            }
            std::tie(path, check) = simplifyChecked(problem, *rawPath, path, check, options, *shortcuts, result);
        } else {
            result["simplification"] = {{"kept", "raw"},
                                        {"reason", solved ? "nothing to simplify (one state)" : "not solved"}};
        }
        writeChecks(check, result);
        validateSeconds = check.seconds;
        if (solved) {
            clearance = minimumClearance(problem, path);
            result["min_clearance"] = {{"distance", clearance->minimum},
                                       {"segment", clearance->segment},
                                       {"t", clearance->t},
                                       {"pose", poseJson(clearance->pose, problem.rotation)},
                                       {"poses_sampled", clearance->posesSampled},
                                       {"at_least", clearance->bounded}};
        }
    }
    result["validate_s"] = validateSeconds;
    std::optional<sim::ReplayResult> replay;
    if (args.flag("replay") && !path.empty()) {
        std::fprintf(stderr, "replaying the path in the simulation...\n");
        sim::ReplayOptions replayOptions;
        replayOptions.progress = replayProgress();
        replay = sim::replayPath(problem, path, replayOptions);
        result["replay"] = replayJson(*replay, problem.rotation);
    }
    result["solved"] = solved;
    result["status"] = status;
    result["path_length"] = lengthOf(path);
    result["path_states"] = path.size();
    result["path"] = nlohmann::json::array();
    for (const auto& p : path) result["path"].push_back(poseJson(p, problem.rotation));

    writeFileAtomic(*outDir + "/result.json", result.dump(2) + "\n");
    writeFileAtomic(*outDir + "/path.csv", sim::formatPathCsv(path, problem.rotation));
    if (const auto omplappFile = args.get("export-omplapp"); omplappFile && solved)
        writeOmplAppPathFile(*omplappFile, path, *loaded.scene);
    if (trajectoryFile && solved)
        writeFileAtomic(*trajectoryFile,
                        trajectoryCsv(path, problem.rotation, problem.scene->movingRadius(), speed, trajectoryStep));
    else if (trajectoryFile)
        std::fprintf(stderr, "no trajectory written to %s: not solved\n", trajectoryFile->c_str());
    std::printf("%s", describe(problem).c_str());
    std::printf("planner      %s, seed %ld\n", plannerName.c_str(), seed);
    std::printf("result       %s (%s) in %.3f s, %zu iterations, %llu collision checks\n", solved ? "SOLVED" : "not solved",
                status.c_str(), seconds, iterations,
                static_cast<unsigned long long>(result["collision_checks"].get<std::uint64_t>()));
    if (!path.empty())
        std::printf("path         %zu states, length %.6g %s, re-validated in %.3f s: pieces %s, triangles %s\n",
                    path.size(), lengthOf(path), loaded.scene->units.c_str(), validateSeconds,
                    result["path_check"]["valid"].get<bool>() ? "collision-free" : "COLLIDE",
                    result["triangle_check"]["valid"].get<bool>() ? "collision-free" : "COLLIDE");
    if (result.contains("simplification")) {
        const auto& s = result["simplification"];
        if (s.contains("time_s"))
            std::printf("simplified   raw %zu states, length %.6g -> %zu states, length %.6g in %.3f s: kept %s%s\n",
                        result["raw_path_states"].get<std::size_t>(), result["raw_path_length"].get<double>(),
                        s["states"].get<std::size_t>(), s["length"].get<double>(), s["time_s"].get<double>(),
                        s["kept"].get<std::string>().c_str(),
                        s.contains("reason") ? (" (" + s["reason"].get<std::string>() + ")").c_str() : "");
        else
            std::printf("simplified   no, kept the raw path (%s)\n", s["reason"].get<std::string>().c_str());
    }
    if (clearance)
        std::printf("clearance    %s%.6g %s, segment %zu at t %.3f, position (%.6g, %.6g, %.6g)\n",
                    clearance->bounded ? "at least " : "", clearance->minimum, loaded.scene->units.c_str(),
                    clearance->segment, clearance->t, clearance->pose.translation.x(), clearance->pose.translation.y(),
                    clearance->pose.translation.z());
    if (replay) std::printf("%s", replaySummary(*replay, loaded.scene->units).c_str());
    std::printf("wrote        %s/result.json, %s/path.csv\n", outDir->c_str(), outDir->c_str());
    if (trajectoryFile && solved) std::printf("wrote        %s\n", trajectoryFile->c_str());
    if (!solved || path.size() < 2) images.animation.clear();  // nothing moves: no animation
    if (args.flag("render") || args.has("animate"))
        for (const auto& f : render::renderPathImages(*loaded.scene, solved ? path : std::vector<Pose>{}, *outDir, images))
            std::printf("wrote        %s\n", f.c_str());
    return solved ? 0 : 1;
}

}  // namespace unbolt::cli
