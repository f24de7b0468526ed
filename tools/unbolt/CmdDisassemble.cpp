// `unbolt disassemble`: the whole disassembly of a multi-part assembly (sequence/).
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "assets/Assemblies.h"
#include "registry/PlannerRegistry.h"
#include "core/AssemblyFolder.h"
#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "sequence/SequenceJson.h"
#include "sequence/SequencePlanner.h"
#include "sim/PathFile.h"
#include "sim/Replay.h"
#include "tools/render/Animation.h"
#include "tools/render/Renderer.h"
#include "tools/render/SceneImages.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/ReplayReport.h"

namespace unbolt::cli {

namespace {

const char* kDisassembleHelp =
    "usage: unbolt disassemble (--assembly DIR | --builtin NAME) --out OUT [options]\n"
    "       unbolt disassemble --builtin NAME --export DIR\n\n"
    "Plans the whole disassembly: the order in which the parts come out and each part's path. DIR is an\n"
    "Assemble-Them-All multi-part folder: 0.<ext> ... N-1.<ext> in assembled pose, optional scenario.json\n"
    "(\"fixed\": [\"0.obj\"] names parts that stay in place; any other part may come out). Each try plans one part\n"
    "out of the parts still present with the part planner; a step counts only when its path holds on the convex\n"
    "pieces and on the ORIGINAL triangles of the parts present at that step and ends disassembled. Writes\n"
    "OUT/sequence.json (order; per step part, path, rotation_center, time, checks, blocked_by; precedence) and\n"
    "OUT/steps/NN-PART/path.csv. Progress on stderr. Exit 0 all parts out, 1 not, 2 bad input.\n\n"
    "  --assembly DIR               multi-part folder\n"
    "  --builtin NAME               a built-in multi-part assembly (`unbolt disassemble --list` names them;\n"
    "                               stack-N and tower-N for N = 2..100)\n"
    "  --export DIR                 with --builtin: write it as a multi-part folder instead of planning\n"
    "  --list                       list the built-in assemblies and the sequence planners\n"
    "  --sequence NAME              sequence planner: batch (default), random, queue, prog-queue\n"
    "  --planner NAME               part planner (default mabrrt; `unbolt scenarios --planners` lists them)\n"
    "  --jobs J                     batch: tries planned at a time, in worker processes (default 1)\n"
    "  --time-limit S               seconds for the whole sequence (default 300)\n"
    "  --slice S                    seconds of a part's first try (default 0.5; random and queue: every try;\n"
    "                               prog-queue: a part's budget is (1 + its failures) slices)\n"
    "  --growth G                   batch: a failed part's next slice is G times longer (default 2)\n"
    "  --no-straight-pulls          batch: do not try the free straight pulls before the part planner\n"
    "  --seed N                     random seed (default 1); the same seed reproduces the sequence's tries\n"
    "  --rotation                   plan each step in SE(3) instead of translation-only R^3\n"
    "  --penetration-tolerance T    allowed penetration depth, scene units (default: the assembly's)\n"
    "  --replay                     replay every step in the Bullet simulation with the parts present at it;\n"
    "                               each step's verdict in sequence.json \"replay\" (later, from the file:\n"
    "                               `unbolt replay --sequence OUT`)\n"
    "  --animate FILE               an animation (.gif, or .mp4 with ffmpeg) of the whole disassembly, one fixed\n"
    "                               camera: each step's part along its path, earlier parts where they ended\n"
    "  --exploded FILE              a PNG of the final state: every part that came out at its path's end\n"
    "  --out OUT                    output folder (created)\n";

void list() {
    std::printf("built-in assemblies (--builtin):\n");
    for (const auto& a : assets::builtinAssemblies()) std::printf("  %-14s %s\n", a.name.c_str(), a.summary.c_str());
    std::printf("  %-14s %s\n", "stack-N", "N-part bolted stack (N = 2..100)");
    std::printf("  %-14s %s\n", "tower-N", "N-part interlocking tower (N = 2..100)");
    std::printf("sequence planners (--sequence):\n");
    for (const auto& s : sequence::sequencePlanners()) std::printf("  %-14s %s\n", s.name.c_str(), s.description.c_str());
}

/// A progress line on stderr: at each round's start, then at most once a second.
std::function<void(const sequence::SequenceProgress&)> progressLine() {
    using Clock = std::chrono::steady_clock;
    auto last = Clock::now() - std::chrono::seconds(10);
    int lastRound = -1;
    return [=](const sequence::SequenceProgress& p) mutable {
        const auto now = Clock::now();
        if (p.round == lastRound && std::chrono::duration<double>(now - last).count() < 1.0) return;
        last = now;
        lastRound = p.round;
        char eta[32] = "?";
        if (p.eta >= 0) std::snprintf(eta, sizeof eta, "%.0f s", p.eta);
        std::fprintf(stderr, "round %d: %zu/%zu candidates planned, %zu parts left, %zu out, %.1f s, ETA %s\n",
                     p.round, p.done, p.candidates, p.partsLeft, p.removed, p.elapsed, eta);
    };
}

/// Every part where it is after the first `done` steps, and the part of step `done` at `moving` (its meshes moved,
/// the parts in their order so each keeps its colour).
/// `spread` (exploded view): each part that came out moved on along its exit by the extents of the parts out
/// before it, so none hides another.
Scene posedScene(const sequence::MultiPartAssembly& a, const sequence::SequenceResult& r, std::size_t done,
                 const Pose& moving, bool spread = false) {
    Scene scene = *a.scene;
    double offset = 0.0;
    for (std::size_t k = 0; k < r.steps.size() && k <= done; ++k) {
        const sequence::Step& step = r.steps[k];
        Pose pose = k < done ? step.result.path.back() : moving;
        const double exit = pose.translation.norm();
        if (spread && exit > 0) {
            const Eigen::Vector3d dir = pose.translation / exit;
            pose.translation += offset * dir;
            offset += a.scene->parts[step.part].bounds().size().cwiseProduct(dir).cwiseAbs().sum() + 0.02 * a.scale;
        }
        Part& part = scene.parts[step.part];
        for (auto& v : part.mesh.vertices) v = applyPose(pose, step.result.rotationCenter, v);
        for (auto& piece : part.pieces)
            for (auto& v : piece.points) v = applyPose(pose, step.result.rotationCenter, v);
    }
    return scene;
}

/// The exploded view and the animation, from one camera framing every part at every pose.
void writeImages(const sequence::MultiPartAssembly& a, const sequence::SequenceResult& r,
                 const std::optional<std::string>& animation, const std::optional<std::string>& exploded) {
    const int width = 960, height = 720, framesPerStep = 16;
    const std::size_t n = r.steps.size();
    const Scene last = posedScene(a, r, n, Pose{}, exploded.has_value());
    Aabb focus;
    for (const auto& p : a.scene->parts) focus.add(p.bounds());
    for (const auto& p : last.parts) focus.add(p.bounds());
    const render::Camera camera =
        render::Camera::framing(focus, Eigen::Vector3d::UnitZ(), static_cast<double>(width) / height);
    render::Renderer renderer(width, height);
    if (exploded) {
        render::writePng(*exploded, renderer.render(last, Pose{}, camera));
        std::printf("wrote        %s\n", exploded->c_str());
    }
    if (!animation) return;
    std::vector<render::Image> frames;
    frames.push_back(renderer.render(*a.scene, Pose{}, camera));
    for (std::size_t k = 0; k < n; ++k) {
        const auto& path = r.steps[k].result.path;
        const double radius = a.scene->parts[r.steps[k].part].bounds().size().norm();
        for (int f = 1; f <= framesPerStep; ++f)
            frames.push_back(renderer.render(
                posedScene(a, r, k, render::poseAlong(path, static_cast<double>(f) / framesPerStep, radius)), Pose{},
                camera));
    }
    auto writer = render::openAnimation(*animation, width, height, 12.0, {&frames.front(), &frames.back()});
    for (std::size_t i = 0; i < frames.size(); ++i) writer->add(frames[i], i == 0 || i + 1 == frames.size() ? 6 : 1);
    writer->finish();
    std::printf("wrote        %s (%zu frames)\n", animation->c_str(), frames.size());
}

/// The terminal summary: the assembly, one line per step, the result.
void printSummary(const sequence::MultiPartAssembly& assembly, const sequence::SequenceResult& result,
                  const sequence::SequenceOptions& options, const nlohmann::json& doc, bool replayed) {
    std::printf("assembly     %s, %zu parts (%zu fixed), tolerance %.6g %s\n", assembly.label.c_str(), assembly.size(),
                doc["fixed"].size(), assembly.tolerance, assembly.scene->units.c_str());
    std::printf("planners     %s / %s, seed %u\n", options.sequencePlanner.c_str(), options.partPlanner.c_str(),
                options.seed);
    for (std::size_t k = 0; k < result.steps.size(); ++k) {
        const sequence::Step& s = result.steps[k];
        std::printf("step %-3zu     %-16s round %d, %s, %.3f s, %llu checks, %zu states%s%s\n", k + 1,
                    assembly.name(s.part).c_str(), s.round, s.result.method.c_str(), s.result.seconds,
                    static_cast<unsigned long long>(s.result.checks), s.result.path.size(),
                    replayed ? (doc["steps"][k]["replay"]["physical"].get<bool>() ? ", PHYSICAL" : ", NOT physical") : "",
                    s.blockedBy.empty() ? "" : (", after " + doc["steps"][k]["blocked_by"].dump()).c_str());
    }
    std::printf("result       %s (%s): %zu parts out in %.3f s, %zu tries in %d rounds, %llu collision checks\n",
                result.success ? "DISASSEMBLED" : "not disassembled", result.status.c_str(), result.steps.size(),
                result.seconds, result.attempts.size(), result.rounds, static_cast<unsigned long long>(result.checks));
}

}  // namespace

int runDisassemble(const std::vector<std::string>& argv) {
    Args args(argv,
              {"assembly", "builtin", "export", "out", "sequence", "planner", "jobs", "time-limit", "slice", "growth",
               "seed", "penetration-tolerance", "animate", "exploded"},
              {"list", "rotation", "replay", "no-straight-pulls"});
    if (args.help()) {
        std::printf("%s", kDisassembleHelp);
        return 0;
    }
    if (args.flag("list")) {
        list();
        return 0;
    }
    const auto folder = args.get("assembly");
    const auto builtin = args.get("builtin");
    if (folder.has_value() == builtin.has_value())
        throw InputError(folder ? "--assembly" : "--builtin", folder ? "goes with --builtin" : "missing",
                         "name the assembly: --assembly DIR or --builtin NAME");
    std::optional<double> tolerance;
    if (args.has("penetration-tolerance")) tolerance = args.number("penetration-tolerance", 0.0, 1e-300, 1e300);
    if (const auto exportDir = args.get("export")) {
        if (!builtin) throw InputError("--export", "goes with --builtin", "export a built-in assembly");
        const assets::MultiPartScenario s = assets::makeAssembly(*builtin);
        exportAssembly(*s.scene, *exportDir);
        std::printf("wrote        %s (%zu parts)\n", exportDir->c_str(), s.scene->parts.size());
        return 0;
    }
    const auto outDir = args.get("out");
    if (!outDir) throw InputError("--out", "missing", "name the folder for sequence.json");
    sequence::SequenceOptions options;
    options.sequencePlanner = args.get("sequence", "batch");
    options.partPlanner = args.get("planner", "mabrrt");
    options.jobs = static_cast<int>(args.integer("jobs", 1, 1, 256));
    options.timeLimit = args.number("time-limit", 300.0, 1e-3, 1e7);
    options.slice = args.number("slice", 0.5, 1e-3, 1e7);
    options.growth = args.number("growth", 2.0, 1.0, 1e3);
    options.seed = static_cast<std::uint32_t>(args.integer("seed", 1, 1, 4294967295L));
    options.straightPulls = !args.flag("no-straight-pulls");
    options.progress = progressLine();
    const bool rotation = args.flag("rotation");
    sequence::checkPlannerNames(options);  // before a long load
    if (const auto file = args.get("animate")) render::checkAnimationFile(*file);  // before planning

    sequence::MultiPartAssembly assembly;
    if (builtin) {
        const assets::MultiPartScenario s = assets::makeAssembly(*builtin);
        assembly = sequence::prepareAssembly(s.scene, tolerance, rotation || s.scene->rotationAllowed, *builtin);
    } else {
        LoadOptions load;
        load.penetrationTolerance = tolerance;
        load.showProgress = true;
        assembly = sequence::loadMultiPartAssembly(*folder, load, rotation);
        if (assembly.scene->rotationAllowed) assembly.rotation = true;
    }
    std::fprintf(stderr, "disassembling %s (%zu parts) with %s / %s, up to %.3g s, %d job(s), seed %u...\n",
                 assembly.label.c_str(), assembly.size(), options.sequencePlanner.c_str(), options.partPlanner.c_str(),
                 options.timeLimit, options.jobs, options.seed);
    const sequence::SequenceResult result = sequence::planSequence(assembly, options);

    nlohmann::json doc = nlohmann::json::parse(sequence::sequenceJson(assembly, result));
    bool physical = true;
    for (std::size_t k = 0; k < result.steps.size(); ++k) {
        const sequence::Step& step = result.steps[k];
        const std::string dir = *outDir + "/" + sequence::stepFolder(k, assembly.name(step.part));
        writeFileAtomic(dir + "/path.csv", sim::formatPathCsv(step.result.path, assembly.rotation));
        if (!args.flag("replay")) continue;
        std::fprintf(stderr, "replaying step %zu of %zu (%s) in the simulation...\n", k + 1, result.steps.size(),
                     assembly.name(step.part).c_str());
        const ExtractionProblem problem = sequence::stepProblem(assembly, step.part, step.present);
        sim::ReplayOptions replay;
        replay.progress = replayProgress();
        const sim::ReplayResult r = sim::replayPath(problem, step.result.path, replay);
        doc["steps"][k]["replay"] = replayJson(r, assembly.rotation);
        physical = physical && r.physical;
    }
    if (args.flag("replay")) doc["replay_physical"] = physical && !result.steps.empty();
    writeFileAtomic(*outDir + "/sequence.json", doc.dump(2) + "\n");

    printSummary(assembly, result, options, doc, args.flag("replay"));
    std::printf("wrote        %s/sequence.json, %zu path.csv\n", outDir->c_str(), result.steps.size());
    if (args.has("animate") || args.has("exploded")) writeImages(assembly, result, args.get("animate"), args.get("exploded"));
    return result.success && (!args.flag("replay") || physical) ? 0 : 1;
}

}  // namespace unbolt::cli
