// `unbolt replay --sequence FILE`: every step of a sequence.json replayed in the Bullet simulation with the parts
// present at it, each with its own verdict.
#include <cstdio>
#include <filesystem>

#include "assets/Assemblies.h"
#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "sequence/Candidate.h"
#include "sequence/SequenceFile.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/ReplayReport.h"

namespace unbolt::cli {

namespace fs = std::filesystem;

namespace {

const char* kReplaySequenceHelp =
    "usage: unbolt replay --sequence FILE [--assembly DIR | --builtin NAME] [options]\n\n"
    "Replays every step of a whole disassembly (FILE: the sequence.json of `unbolt disassemble`, or its --out\n"
    "folder) in the Bullet simulation: each step's part driven along its path with the parts present at that step,\n"
    "each step with its own verdict (followed, penetration, separated). The assembly is the one sequence.json names\n"
    "(a built-in, or its folder, found from here or beside FILE) unless given. Exit 0 every step physical, 1 not,\n"
    "2 bad input.\n\n"
    "  --sequence FILE              sequence.json, or the folder holding it\n"
    "  --assembly DIR               the multi-part folder it was planned on (default: sequence.json \"assembly\")\n"
    "  --builtin NAME               the built-in assembly it was planned on\n"
    "  --follow-factor F            followed = tracking error <= F x penetration tolerance (default 5)\n"
    "  --speed-fraction F           reference advance per 1 ms step, fraction of L (default 5e-4)\n"
    "  --out DIR                    also write DIR/replay.json (per step the verdict, and replay_physical)\n";

/// The assembly named on the command line, else the one sequence.json names (a folder from here or beside the
/// file, else a built-in).
sequence::MultiPartAssembly assemblyOf(const Args& args, const sequence::RecordedSequence& seq) {
    auto folder = args.get("assembly");
    auto builtin = args.get("builtin");
    if (folder && builtin) throw InputError("--assembly", "goes without --builtin", "name one assembly");
    if (!folder && !builtin) {
        const fs::path named = seq.assembly, beside = fs::path(seq.file).parent_path() / seq.assembly;
        std::error_code ec;
        if (fs::is_directory(named, ec)) folder = named.string();
        else if (named.is_relative() && fs::is_directory(beside, ec)) folder = beside.string();
        else builtin = seq.assembly;
    }
    if (builtin) {
        try {
            const assets::MultiPartScenario s = assets::makeAssembly(*builtin);
            return sequence::prepareAssembly(s.scene, seq.tolerance, seq.rotation, *builtin);
        } catch (const InputError& e) {
            if (args.has("builtin")) throw;
            throw InputError(seq.file + ": assembly", "names \"" + seq.assembly + "\", neither a built-in nor a folder found",
                             "pass --assembly DIR (the folder it was planned on) or --builtin NAME");
        }
    }
    LoadOptions load;
    load.penetrationTolerance = seq.tolerance;
    load.showProgress = true;
    return sequence::loadMultiPartAssembly(*folder, load, seq.rotation);
}

}  // namespace

int runReplaySequence(const std::vector<std::string>& argv) {
    Args args(argv, {"sequence", "assembly", "builtin", "follow-factor", "speed-fraction", "out"}, {});
    if (args.help()) {
        std::printf("%s", kReplaySequenceHelp);
        return 0;
    }
    const auto file = args.get("sequence");
    if (!file) throw InputError("--sequence", "missing", "name the sequence.json of `unbolt disassemble`");
    sim::ReplayOptions options;
    options.followFactor = args.number("follow-factor", options.followFactor, 1e-6, 1e9);
    options.stepFraction = args.number("speed-fraction", options.stepFraction, 1e-9, 1.0);
    if (args.has("speed-fraction")) options.maxStepTolerances = 0.0;  // the speed asked for
    const sequence::RecordedSequence seq = sequence::readSequenceFile(*file);
    const sequence::MultiPartAssembly assembly = assemblyOf(args, seq);
    const std::vector<sequence::ReplayStep> steps = sequence::matchSteps(seq, assembly);
    nlohmann::json doc = {{"sequence_file", seq.file}, {"assembly", assembly.label},
                          {"penetration_tolerance", assembly.tolerance}, {"steps", nlohmann::json::array()}};
    bool physical = true;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const sequence::ReplayStep& s = steps[k];
        std::fprintf(stderr, "replaying step %zu of %zu (%s) in the simulation...\n", k + 1, steps.size(),
                     assembly.name(s.part).c_str());
        const ExtractionProblem problem = sequence::stepProblem(assembly, s.part, s.present);
        options.progress = replayProgress();
        const sim::ReplayResult r = sim::replayPath(problem, s.path, options);
        physical = physical && r.physical;
        std::printf("step %-3zu     %-16s %s: %s, max penetration %.3g %s, %s, %zu other part%s present\n", k + 1,
                    assembly.name(s.part).c_str(), r.physical ? "PHYSICAL" : "NOT PHYSICAL",
                    r.followed ? "followed" : "did NOT follow", r.maxPenetration, assembly.scene->units.c_str(),
                    r.separated ? "separated" : "NOT separated", s.present.size(), s.present.size() == 1 ? "" : "s");
        nlohmann::json j = replayJson(r, assembly.rotation);
        j["step"] = k + 1;
        j["part"] = assembly.name(s.part);
        doc["steps"].push_back(std::move(j));
    }
    doc["replay_physical"] = physical;
    std::printf("result       %s: %zu steps of %s replayed\n", physical ? "every step PHYSICAL" : "NOT every step physical",
                steps.size(), assembly.label.c_str());
    if (const auto out = args.get("out")) {
        writeFileAtomic(*out + "/replay.json", doc.dump(2) + "\n");
        std::printf("wrote        %s/replay.json\n", out->c_str());
    }
    return physical ? 0 : 1;
}

}  // namespace unbolt::cli
