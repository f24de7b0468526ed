#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "sim/PathFile.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/ReplayReport.h"
#include "tools/unbolt/OmplAppCli.h"
#include "tools/unbolt/SceneSource.h"

namespace unbolt::cli {

namespace {
const char* kReplayHelp =
    "usage: unbolt replay (--scenario NAME | --assembly DIR | --problem FILE.cfg) [--path FILE] [options]\n"
    "       unbolt replay --sequence FILE [options]    every step of a whole disassembly (sequence.json);\n"
    "                                                  its options: `unbolt replay --sequence FILE --help`\n\n"
    "Drives the moving part along a saved path (path.csv of `unbolt plan`, any planner) in the Bullet\n"
    "simulation with a stiff tracking force, and reports whether it followed, the deepest penetration, the\n"
    "contact impulses and whether it ended physically separated. Exit 0 physical (followed, within the\n"
    "penetration tolerance, separated), 1 not, 2 bad input.\n\n"
    "%s"
    "  --path FILE                  the path (header x,y,z or x,y,z,qx,qy,qz,qw, one state per line); without it a\n"
    "                               built-in scenario replays its reference path\n"
    "  --follow-factor F            followed = tracking error <= F x penetration tolerance (default 5)\n"
    "  --speed-fraction F           reference advance per 1 ms step, fraction of L (default 5e-4, and at most one\n"
    "                               penetration tolerance: a tight passage replays slower; given, it is kept as is)\n"
    "  --out DIR                    also write DIR/replay.json and DIR/replay_path.csv (simulated poses)\n";

}  // namespace

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

nlohmann::json replayJson(const sim::ReplayResult& r, bool rotation) {
    nlohmann::json final = {r.finalPose.translation.x(), r.finalPose.translation.y(), r.finalPose.translation.z()};
    if (rotation)
        for (double v : {r.finalPose.rotation.x(), r.finalPose.rotation.y(), r.finalPose.rotation.z(),
                         r.finalPose.rotation.w()})
            final.push_back(v);
    // The verdict, how closely the part followed, what the contacts did, the simulation's extent.
    return {{"followed", r.followed}, {"max_penetration", r.maxPenetration}, {"separated", r.separated},
            {"physical", r.physical}, {"status", r.status}, {"geometry", r.geometry},
            {"follow_tolerance", r.followTolerance}, {"max_tracking_error", r.maxTrackingError},
            {"final_tracking_error", r.finalTrackingError},
            {"max_orientation_error_deg", r.maxOrientationError * kDegrees},
            {"final_orientation_error_deg", r.finalOrientationError * kDegrees},
            {"reference_turn_deg", r.referenceTurn * kDegrees}, {"first_deviation_segment", r.firstDeviationSegment},
            {"max_bullet_depth", r.maxBulletDepth}, {"max_contact_impulse", r.maxContactImpulse},
            {"total_contact_impulse", r.totalContactImpulse}, {"contact_steps", r.contactSteps},
            {"clear_steps", r.clearSteps}, {"steps", r.steps}, {"simulated_time_s", r.simulatedTime},
            {"wall_time_s", r.wallTime}, {"final_pose", final}};
}

std::function<void(std::size_t, std::size_t)> replayProgress() {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto last = t0 - std::chrono::seconds(10);  // the first line at 2 s
    const bool tty = ::isatty(2);
    return [=](std::size_t done, std::size_t total) mutable {
        const auto now = Clock::now();
        const double s = std::chrono::duration<double>(now - t0).count();
        if (s < 2.0 || (!tty && std::chrono::duration<double>(now - last).count() < 10.0)) return;
        last = now;
        std::fprintf(stderr, "%sreplaying: step %zu of %zu (%.0f %%), %.0f s%s", tty ? "\r\033[K" : "", done, total,
                     100.0 * static_cast<double>(done) / static_cast<double>(std::max<std::size_t>(total, 1)), s,
                     tty ? "" : "\n");
        if (tty && done + 256 >= total) std::fprintf(stderr, "\r\033[K");
    };
}

std::string replaySummary(const sim::ReplayResult& r, const std::string& units) {
    char buf[1024];
    // Bullet's impulses on a part of unit mass: mass x length / time.
    std::snprintf(buf, sizeof buf, "largest contact impulse of a step %.3g (unit mass x %s/s)", r.maxContactImpulse,
                  units.c_str());
    const std::string impulse = r.maxContactImpulse > 0 ? std::string(buf) : std::string("no contact impulse");
    std::snprintf(buf, sizeof buf,
                  "replay       %s: %s, max penetration %.3g %s, %s (status %s)\n"
                  "             tracking error max %.3g %s (tolerance %.3g), %zu steps, %zu in contact, %zu proven clear, "
                  "%s\n"
                  "             simulated: %s\n",
                  r.physical ? "PHYSICAL" : "NOT PHYSICAL", r.followed ? "followed" : "did NOT follow",
                  r.maxPenetration, units.c_str(), r.separated ? "separated" : "NOT separated", r.status.c_str(),
                  r.maxTrackingError, units.c_str(), r.followTolerance, r.steps, r.contactSteps, r.clearSteps, impulse.c_str(),
                  r.geometry.c_str());
    std::string out = buf;
    if (r.referenceTurn > 0.0 || r.maxOrientationError > 0.0) {
        std::snprintf(buf, sizeof buf, "             orientation error max %.3g deg, final %.3g deg (the path turns %.3g deg)\n",
                      r.maxOrientationError * kDegrees, r.finalOrientationError * kDegrees, r.referenceTurn * kDegrees);
        out += buf;
    }
    return out;
}

int runReplay(const std::vector<std::string>& argv) {
    for (const std::string& a : argv)
        if (a == "--sequence" || a.rfind("--sequence=", 0) == 0) return runReplaySequence(argv);
    std::set<std::string> valued = kSceneOptions;
    valued.insert({"path", "follow-factor", "speed-fraction", "out"});
    Args args(argv, valued, kSceneFlags);
    if (args.help()) {
        std::printf(kReplayHelp, kSceneHelp);
        return 0;
    }
    const auto pathFile = args.get("path");
    if (!pathFile && !args.has("scenario"))
        throw InputError("--path", "missing", "name the path.csv to replay (a built-in scenario replays its reference path)");
    sim::ReplayOptions options;
    options.followFactor = args.number("follow-factor", options.followFactor, 1e-6, 1e9);
    options.stepFraction = args.number("speed-fraction", options.stepFraction, 1e-9, 1.0);
    if (args.has("speed-fraction")) options.maxStepTolerances = 0.0;  // the speed asked for
    const auto outDir = args.get("out");
    options.keepTrajectory = outDir.has_value();
    const LoadedScene loaded = loadScene(args);
    const ExtractionProblem problem = makeProblem(loaded.scene, problemOptions(args, *loaded.scene));
    std::vector<Pose> path;
    if (pathFile) {
        if (auto omplapp = readOmplAppPathFile(*pathFile, *loaded.scene, problem.rotation))
            path = *omplapp;
        else
            path = sim::readPathCsv(*pathFile, problem);
    } else
        path = referencePoses(args);
    const std::string pathLabel = pathFile ? *pathFile : std::string("the reference path");
    std::fprintf(stderr, "replaying %zu states of %s on %s...\n", path.size(), pathLabel.c_str(), loaded.label.c_str());
    options.progress = replayProgress();
    const sim::ReplayResult r = sim::replayPath(problem, path, options);
    std::printf("%s", replaySummary(r, loaded.scene->units).c_str());
    if (outDir) {
        nlohmann::json j = replayJson(r, problem.rotation);
        j["scenario"] = loaded.label;
        j["path_file"] = pathFile ? *pathFile : "reference";
        j["penetration_tolerance"] = problem.tolerance;
        writeFileAtomic(*outDir + "/replay.json", j.dump(2) + "\n");
        writeFileAtomic(*outDir + "/replay_path.csv", sim::formatPathCsv(r.trajectory, problem.rotation));
        std::printf("wrote        %s/replay.json, %s/replay_path.csv\n", outDir->c_str(), outDir->c_str());
    }
    return r.physical ? 0 : 1;
}

}  // namespace unbolt::cli
