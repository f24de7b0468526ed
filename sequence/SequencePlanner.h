#pragma once
// Whole disassembly: the order in which the parts come out and each part's path. A sequence planner decides
// which part is tried next with how much time; a part planner from the planner registry plans each try.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sequence/Assembly.h"
#include "sequence/Candidate.h"

namespace unbolt::sequence {

struct SequenceProgress {
    int round = 0;
    std::size_t candidates = 0;  ///< planned in this round (batch) or 1 (one try at a time)
    std::size_t done = 0;        ///< of them finished
    std::size_t partsLeft = 0;   ///< parts still to come out
    std::size_t removed = 0;
    double elapsed = 0.0;
    double eta = -1.0;  ///< seconds, from the pace so far (< 0: unknown)
};

struct SequenceOptions {
    std::string sequencePlanner = "batch";  ///< sequencePlanners() names
    std::string partPlanner = "mabrrt";     ///< planner registry name
    int jobs = 1;             ///< batch: candidates planned at a time (worker processes)
    double timeLimit = 300;   ///< seconds for the whole sequence (wall clock)
    double slice = 0.5;       ///< seconds: a part's first try (random, queue: every try; prog-queue: the unit)
    double growth = 2.0;      ///< batch: each failure multiplies the part's next slice by this
    std::uint32_t seed = 1;   ///< reproduces the sequence (each try gets its own seed from it)
    bool straightPulls = true;  ///< batch: try the free straight pulls (26 directions) before the part planner
    std::function<void(const SequenceProgress&)> progress;
};

/// One try of one part.
struct Attempt {
    std::size_t part = 0;
    int round = 0;
    bool solved = false;
    std::string status, method;
    double seconds = 0.0, slice = 0.0;
    std::uint64_t checks = 0;
    std::size_t present = 0;            ///< parts present besides it
    std::vector<std::size_t> blockers;  ///< failed tries: the parts that stop its straight pulls
};

/// One part out: its path (poses relative to assembled about result.rotationCenter) and the final check on the
/// pieces and the original triangles of the parts present at that step.
struct Step {
    std::size_t part = 0;
    int round = 0;
    CandidateResult result;
    std::vector<std::size_t> present;    ///< the parts present at this step besides it
    std::vector<std::size_t> blockedBy;  ///< parts that blocked it in earlier tries (precedence: they come first)
    double slice = 0.0;                  ///< the time slice of the try that took it out
};

struct SequenceResult {
    std::string sequencePlanner, partPlanner;
    std::uint32_t seed = 1;
    bool success = false;           ///< every part that may move is out (without fixed parts: all but one)
    std::string status;             ///< "success", "timeout", "stuck" (no try left), "trials" (random's cap)
    std::vector<Step> steps;
    std::vector<Attempt> attempts;  ///< every try, in the order planned
    std::vector<std::size_t> remaining;  ///< parts left in place at the end
    double seconds = 0.0;           ///< wall clock of the whole sequence
    std::uint64_t checks = 0;       ///< collision queries of every try and re-check
    int rounds = 0;
    std::size_t structuresBuilt = 0;  ///< pair collision structures of the blocking analysis (each pair once)
};

struct SequencePlannerInfo {
    std::string name, description;
};
/// batch (unbolt's), random, queue, prog-queue (Assemble-Them-All's).
const std::vector<SequencePlannerInfo>& sequencePlanners();

/// Throws InputError (naming the known ones) for an unknown sequence or part planner in `options`.
void checkPlannerNames(const SequenceOptions& options);

/// Plans the whole disassembly. Throws InputError for an unknown sequence or part planner, and for two parts
/// whose pieces already overlap deeper than the tolerance at the assembled pose (naming both).
SequenceResult planSequence(const MultiPartAssembly& assembly, const SequenceOptions& options);

}  // namespace unbolt::sequence
