#pragma once
// One candidate extraction of a whole disassembly: a part planned out of the parts still present, and the
// runner that plans a batch of candidates in parallel worker processes.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/PathCheck.h"
#include "sequence/Assembly.h"
#include "sequence/Blocking.h"

namespace unbolt::sequence {

struct CandidateTask {
    std::size_t part = 0;
    std::vector<std::size_t> others;  ///< the parts present besides `part`
    std::string planner = "mabrrt";   ///< part planner, by registry name
    double seconds = 1.0;             ///< time slice of the part planner
    std::uint32_t seed = 1;           ///< OMPL's seed for this candidate (set before its problem is built)
    std::vector<FreePull> straight;   ///< straight pulls to try before the planner (each checked like a path)
    bool usePlanner = true;           ///< false: the straight pulls only
};

struct CandidateResult {
    std::size_t part = 0;
    bool solved = false;   ///< a path that holds on the pieces and on the original triangles and ends disassembled
    std::string status;    ///< the planner's status, "straight-pull", or why the path was refused
    std::string method;    ///< "straight-pull" or the planner's name
    double seconds = 0.0;  ///< planning time (problem set-up, straight pulls, planner, final check)
    std::uint64_t checks = 0;  ///< collision queries of this candidate's problem
    std::vector<Pose> path;
    Eigen::Vector3d rotationCenter = Eigen::Vector3d::Zero();
    PathCheckResult pieces, triangles;  ///< the final check of `path` (when there is one)
};

/// Plans one candidate in this process: builds the problem from the already built parts, tries the straight
/// pulls, then the planner for task.seconds; the result is solved only when the path passes the final check
/// (pieces and original triangles, ending disassembled), as `unbolt plan` decides.
CandidateResult planCandidate(const MultiPartAssembly& assembly, const CandidateTask& task);

/// The extraction problem of `part` among `others` (the parts already built; the assembly's tolerance and
/// state space).
ExtractionProblem stepProblem(const MultiPartAssembly& assembly, std::size_t part, const std::vector<std::size_t>& others);

/// Final check of `path` for `part` among `others`: on the pieces and on the original triangles.
CandidateResult checkStep(const MultiPartAssembly& assembly, std::size_t part, const std::vector<std::size_t>& others,
                          const std::vector<Pose>& path);

/// Plans every task, up to `jobs` at a time in forked worker processes (jobs 1: in this process), and returns
/// the results in the tasks' order. `done(i)` is called in this process as task i finishes. A task started less
/// than its slice before `secondsLeft` runs out gets what is left; one due after it is not run (status
/// "sequence-time-limit").
std::vector<CandidateResult> runCandidates(const MultiPartAssembly& assembly, const std::vector<CandidateTask>& tasks,
                                           int jobs, const std::function<void(std::size_t)>& done = {},
                                           double secondsLeft = 1e300);

}  // namespace unbolt::sequence
