// unbolt plan: the arguments of one plan, runPipeline (tools/unbolt/PlanPipeline.h), its files and its summary.
#include <nlohmann/json.hpp>
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <limits>

#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "registry/PlannerRegistry.h"
#include "sim/PathFile.h"
#include "tools/render/SceneImages.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/CmdRenderCaption.h"
#include "tools/unbolt/ImageOptions.h"
#include "tools/unbolt/OmplAppCli.h"
#include "tools/unbolt/PlanPipeline.h"
#include "tools/unbolt/ReplayReport.h"
#include "tools/unbolt/SceneSource.h"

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
    "  --param NAME=VALUE           set a parameter of the planner (an OMPL parameter it declares; repeatable;\n"
    "                               an unknown NAME is an error listing the planner's); result.json's \"params\"\n"
    "                               records them. With --problem, the .cfg's [planner] options of the planner's\n"
    "                               first instance (rrt.range = 5) are set too; --param wins over them\n"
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
    "  --out DIR                    output folder (created); start.png, end.png or frame_NNN.png an earlier run left\n"
    "                               there and this one does not rewrite are removed (said on stderr)\n";

/// The plan the arguments ask for (what does not depend on the scene).
PlanRequest planRequest(const Args& args) {
    PlanRequest r;
    r.planner = args.get("planner", "mabrrt");
    r.params = parsePlannerParams(args.all("param"));
    r.timeLimit = args.number("time-limit", 30.0, 1e-3, 1e7);
    r.seed = args.integer("seed", 1, 0, 4294967295L);
    r.maxChecks = args.integer("max-checks", 0, 1, std::numeric_limits<long>::max());  // 0: not given
    r.trace = args.flag("trace");
    r.simplify = !args.flag("no-simplify");
    if (!r.simplify && (args.has("simplify-time") || args.flag("smooth")))
        throw InputError(args.has("smooth") ? "--smooth" : "--simplify-time", "does not go with --no-simplify",
                         "drop one of them");
    r.simplifyTime = args.number("simplify-time", kSimplifyTimeFraction * r.timeLimit, 0.0, 1e7);
    r.smooth = args.flag("smooth");
    r.replay = args.flag("replay");
    if (!plannerRegistry().find(r.planner)) plannerRegistry().create(r.planner, {});  // throws, naming the known
    return r;
}

Args planArgs(const std::vector<std::string>& argv) {
    std::set<std::string> valued = kSceneOptions;
    valued.insert({"planner", "time-limit", "max-checks", "seed", "out", "simplify-time", "export-trajectory", "speed",
                   "trajectory-step", "export-omplapp", "insert-direction"});
    valued.insert(kImageOptions.begin(), kImageOptions.end());
    std::set<std::string> flags = kSceneFlags;
    flags.insert({"trace", "render", "replay", "no-simplify", "smooth", "insert"});
    flags.insert(kImageFlags.begin(), kImageFlags.end());
    return Args(argv, valued, flags, {"param"});
}

/// The summary lines of a plan on stdout.
void printSummary(const ExtractionProblem& problem, const PlanOutcome& out, const std::string& units) {
    const nlohmann::json& result = out.result;
    std::printf("%s", describe(problem).c_str());
    std::printf("planner      %s, seed %ld\n", result["planner"].get<std::string>().c_str(), result["seed"].get<long>());
    for (const auto& [name, value] : result["params"].items())
        std::printf("parameter    %s = %s\n", name.c_str(), value.get<std::string>().c_str());
    const std::size_t iterations = result["iterations"].get<std::size_t>();
    std::string work = std::to_string(iterations) + (out.loopIterations ? " iterations" : " tree vertices");
    if (out.loopIterations && iterations == 0 && out.solved) work = "solved by the probes before the RRT loop, 0 iterations";
    std::printf("result       %s (%s) in %s, %s, %llu collision checks\n", out.solved ? "SOLVED" : "not solved",
                result["status"].get<std::string>().c_str(), readableSeconds(result["time_s"].get<double>()).c_str(),
                work.c_str(), static_cast<unsigned long long>(result["collision_checks"].get<std::uint64_t>()));
    // In SE(3) every length is the translation's (the path's turn is not in it).
    const char* length = problem.rotation ? "translation length" : "length";
    if (!out.path.empty())
        std::printf("path         %zu states, %s %.6g %s, re-validated in %s: pieces %s, triangles %s\n",
                    out.path.size(), length, result["path_length"].get<double>(), units.c_str(),
                    readableSeconds(result["validate_s"].get<double>()).c_str(),
                    result["path_check"]["valid"].get<bool>() ? "collision-free" : "COLLIDE",
                    result["triangle_check"]["valid"].get<bool>() ? "collision-free" : "COLLIDE");
    if (result.contains("simplification")) {
        const auto& s = result["simplification"];
        if (s.contains("time_s"))
            std::printf("simplified   raw %zu states, %s %.6g %s -> %zu states, %s %.6g %s in %s: kept %s%s\n",
                        result["raw_path_states"].get<std::size_t>(), length, result["raw_path_length"].get<double>(),
                        units.c_str(), s["states"].get<std::size_t>(), length, s["length"].get<double>(), units.c_str(),
                        readableSeconds(s["time_s"].get<double>()).c_str(),
                        s["kept"].get<std::string>().c_str(),
                        s.contains("reason") ? (" (" + s["reason"].get<std::string>() + ")").c_str() : "");
        else
            std::printf("simplified   no, kept the raw path (%s)\n", s["reason"].get<std::string>().c_str());
    }
    if (const auto& c = out.clearance)
        std::printf("clearance    %s%.6g %s, segment %zu at t %.3f, position (%.6g, %.6g, %.6g)\n",
                    c->bounded ? "at least " : "", c->minimum, units.c_str(), c->segment, c->t,
                    c->pose.translation.x(), c->pose.translation.y(), c->pose.translation.z());
    if (out.replay) std::printf("%s", replaySummary(*out.replay, units).c_str());
    for (const auto& w : result.value("warnings", nlohmann::json::array()))
        std::printf("warning      %s\n", w.get<std::string>().c_str());
}

}  // namespace

int runPlan(const std::vector<std::string>& argv) {
    const Args args = planArgs(argv);
    if (args.help()) {
        std::printf(kPlanHelp, kSceneHelp, kImageHelp, kSimplifyTimeFraction, kTrajectorySpeedFraction,
                    kTrajectoryStepFraction);
        return 0;
    }
    const auto outDir = args.get("out");
    if (!outDir) throw InputError("--out", "missing", "name the folder for result.json and path.csv");
    PlanRequest request = planRequest(args);
    const auto trajectoryFile = args.get("export-trajectory");
    for (const char* o : {"speed", "trajectory-step"})
        if (args.has(o) && !trajectoryFile)
            throw InputError(std::string("--") + o, "goes with --export-trajectory", "add --export-trajectory FILE.csv");
    render::ImageSettings images = imageSettings(args);  // before planning: --animate's format, ffmpeg
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(request.seed));

    LoadedScene loaded = loadScene(args);
    if (args.flag("insert")) loaded.scene = insertionScene(args, loaded.scene);  // from extracted to assembled
    const ExtractionProblem problem = makeProblem(loaded.scene, problemOptions(args, *loaded.scene));
    request.params = problemPlannerParams(problem, request);  // a .cfg's [planner] options, under --param
    if (args.flag("insert"))
        request.wrapPlanner = [&](const ompl::base::PlannerPtr& p) { return insertionPlanner(args, p, problem); };
    const double tiny = std::numeric_limits<double>::min();
    const double speed = args.number("speed", kTrajectorySpeedFraction * problem.scale, tiny, 1e300);
    const double trajectoryStep = args.number("trajectory-step", kTrajectoryStepFraction * problem.scale, tiny, 1e300);

    const PlanOutcome out = runPipeline(problem, loaded.label, request);
    if (!out.traceCsv.empty()) writeFileAtomic(*outDir + "/trace.csv", out.traceCsv);  // whole or not at all
    if (!out.plannerData.is_null()) writeFileAtomic(*outDir + "/planner.json", out.plannerData.dump() + "\n");
    writeFileAtomic(*outDir + "/result.json", out.result.dump(2) + "\n");
    writeFileAtomic(*outDir + "/path.csv", sim::formatPathCsv(out.path, problem.rotation));
    if (const auto omplappFile = args.get("export-omplapp"); omplappFile && out.solved)
        writeOmplAppPathFile(*omplappFile, out.path, *loaded.scene);
    if (trajectoryFile && out.solved)
        writeFileAtomic(*trajectoryFile, trajectoryCsv(out.path, problem.rotation, problem.scene->movingRadius(), speed,
                                                       trajectoryStep));
    else if (trajectoryFile)
        std::fprintf(stderr, "no trajectory written to %s: not solved\n", trajectoryFile->c_str());
    printSummary(problem, out, loaded.scene->units);
    std::printf("wrote        %s/result.json, %s/path.csv\n", outDir->c_str(), outDir->c_str());
    if (trajectoryFile && out.solved) std::printf("wrote        %s\n", trajectoryFile->c_str());
    if (!out.solved || out.path.size() < 2) images.animation.clear();  // nothing moves: no animation
    std::vector<std::filesystem::path> rendered;
    if (!args.flag("no-caption")) images.caption = renderCaption(args, loaded, &out.result);
    if (args.flag("render") || args.has("animate"))
        rendered = render::renderPathImages(*loaded.scene, out.solved ? out.path : std::vector<Pose>{}, *outDir, images);
    for (const auto& f : rendered) std::printf("wrote        %s\n", f.c_str());
    removeStaleImages(*outDir, rendered);
    return out.solved ? 0 : 1;
}

}  // namespace unbolt::cli
