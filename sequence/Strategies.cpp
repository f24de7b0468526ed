// The sequence planners: batch (unbolt's) and Assemble-Them-All's random, queue and progressive queue.
#include <algorithm>
#include <cmath>

#include "sequence/detail/Engine.h"

namespace unbolt::sequence::detail {

namespace {

/// Plans one try in this process and takes it in; returns whether the part came out.
bool tryOne(Engine& e, std::size_t part, double seconds, int round) {
    std::vector<CandidateTask> tasks = {e.task(part, std::min(seconds, std::max(1e-3, e.remaining())))};
    e.report(round, 1, 0);
    std::vector<CandidateResult> results = runCandidates(e.assembly, tasks, 1, {}, e.remaining());
    return e.absorb(tasks, results, round) > 0;
}

}  // namespace

void runBatch(Engine& e) {
    const SequenceOptions& o = e.options;
    const std::size_t n = e.assembly.size();
    std::vector<int> failures(n, 0);
    std::vector<bool> due(n, true);  // first round: every part
    int round = 0;
    // Runs one batch of tries; parts that came out make the parts they blocked due again. Returns how many came out.
    auto run = [&](std::vector<CandidateTask>& tasks, bool planned) {
        std::size_t finished = 0;
        e.report(round, tasks.size(), 0);
        std::vector<CandidateResult> results = runCandidates(
            e.assembly, tasks, o.jobs, [&](std::size_t) { e.report(round, tasks.size(), ++finished); }, e.remaining());
        const std::size_t before = e.result.steps.size();
        const std::size_t removed = e.absorb(tasks, results, round);
        for (const CandidateTask& t : tasks)
            if (e.present[t.part] && planned) ++failures[t.part];
        for (std::size_t k = before; k < e.result.steps.size(); ++k)
            for (std::size_t p : e.movable())
                if (e.blockedBy[p].count(e.result.steps[k].part)) due[p] = true;
        return removed;
    };
    while (!e.done()) {
        if (e.remaining() <= 0) {
            e.finish("timeout");
            return;
        }
        ++round;
        e.result.rounds = round;
        // The due parts' straight pulls first (cheap); a part whose every pull is blocked waits for a blocker.
        std::vector<CandidateTask> pulls;
        for (std::size_t p : e.movable()) {
            if (!due[p]) continue;
            due[p] = false;
            const BlockingReport report = e.blocking.analyse(p, e.present);
            if (report.free.empty()) {  // held this round: its blockers come first
                e.blockedBy[p].insert(report.blockers.begin(), report.blockers.end());
                continue;
            }
            if (!o.straightPulls) continue;
            pulls.push_back(e.task(p, 0.0, &report));
            pulls.back().usePlanner = false;
        }
        // Without a fixed part the last one stays: no more tries than parts still to come out.
        if (pulls.size() > e.partsLeft()) pulls.resize(e.partsLeft());
        if (!pulls.empty() && run(pulls, false) > 0) continue;
        // No straight pull took a part out: every part left gets the part planner, its slice grown by its failures.
        std::vector<CandidateTask> tasks;
        for (std::size_t p : e.movable()) {
            const BlockingReport report = e.blocking.analyse(p, e.present);
            tasks.push_back(e.task(p, std::min(o.slice * std::pow(o.growth, failures[p]), e.remaining()), &report));
            tasks.back().straight.clear();
        }
        if (tasks.size() > e.partsLeft()) tasks.resize(e.partsLeft());
        run(tasks, true);
    }
    e.finish("success");
}

void runRandom(Engine& e) {
    const std::size_t n = e.assembly.size();
    const std::size_t maxTrials = (1 + n) * n / 2 - 1;  // Assemble-Them-All's cap on tries
    std::size_t trials = 0;
    while (!e.done()) {
        if (trials >= maxTrials) {
            e.finish("trials");
            return;
        }
        if (e.remaining() <= 0) {
            e.finish("timeout");
            return;
        }
        const std::vector<std::size_t> movable = e.movable();
        std::uniform_int_distribution<std::size_t> pick(0, movable.size() - 1);
        ++trials;
        tryOne(e, movable[pick(e.rng)], e.options.slice, static_cast<int>(trials));
        e.result.rounds = static_cast<int>(trials);
    }
    e.finish("success");
}

void runQueue(Engine& e, bool progressive) {
    const std::size_t n = e.assembly.size();
    const std::size_t maxTrials = (1 + n) * n / 2 - 1;
    std::vector<std::size_t> active = e.movable();
    std::shuffle(active.begin(), active.end(), e.rng);
    std::vector<std::size_t> lastActive = active, inactive;
    std::vector<int> depth(n, 1);  // prog-queue: a part's budget in slices, one more per failure
    std::size_t trials = 0;
    int pass = 1;
    while (!e.done()) {
        if (!progressive && trials >= maxTrials) {
            e.finish("trials");
            return;
        }
        if (e.remaining() <= 0) {
            e.finish("timeout");
            return;
        }
        const std::size_t part = active.front();
        active.erase(active.begin());
        ++trials;
        const double budget = progressive ? depth[part] * e.options.slice : e.options.slice;
        if (!tryOne(e, part, budget, pass)) {
            inactive.push_back(part);
            ++depth[part];
        }
        e.result.rounds = pass;
        if (e.done()) break;
        if (active.empty()) {
            active = inactive;
            inactive.clear();
            ++pass;
            if (!progressive && active == lastActive) {
                e.finish("stuck");
                return;
            }
            lastActive = active;
        }
    }
    e.finish("success");
}

}  // namespace unbolt::sequence::detail
