#pragma once
// Private to sequence/: the state every sequence planner shares (parts present, tries, the blocking analysis).
#include <chrono>
#include <random>
#include <set>

#include "sequence/Blocking.h"
#include "sequence/SequencePlanner.h"

namespace unbolt::sequence::detail {

class Engine {
public:
    Engine(const MultiPartAssembly& assembly, const SequenceOptions& options);

    const MultiPartAssembly& assembly;
    const SequenceOptions& options;
    BlockingAnalysis blocking;
    std::vector<bool> present;
    std::vector<int> tries;                      ///< per part, tries so far
    std::vector<std::set<std::size_t>> blockedBy;  ///< per part, union over its failed tries
    SequenceResult result;
    std::mt19937 rng;  ///< the sequence planner's own draws (random's pick, the queues' shuffle)

    bool done() const;
    std::vector<std::size_t> movable() const;  ///< present parts that may come out
    std::size_t partsLeft() const;
    std::vector<std::size_t> othersOf(std::size_t part) const;
    double elapsed() const;
    double remaining() const { return options.timeLimit - elapsed(); }
    /// A try of `part` with `seconds`, its own seed; with the free straight pulls of `report` when given.
    CandidateTask task(std::size_t part, double seconds, const BlockingReport* report = nullptr) const;
    /// Takes in a finished batch, in the tasks' order: a solved try takes its part out (re-checked on the parts
    /// then present when an earlier one of the batch came out first); a failed one records its blockers.
    /// Returns how many parts came out.
    std::size_t absorb(const std::vector<CandidateTask>& tasks, std::vector<CandidateResult>& results, int round);
    void report(int round, std::size_t candidates, std::size_t finished) const;
    /// Sets the end status and totals.
    SequenceResult finish(const std::string& status);

private:
    std::chrono::steady_clock::time_point start_;
};

void runBatch(Engine& engine);
void runRandom(Engine& engine);
void runQueue(Engine& engine, bool progressive);

}  // namespace unbolt::sequence::detail
