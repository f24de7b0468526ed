#include "sequence/SequencePlanner.h"

#include <ompl/util/Console.h>

#include <algorithm>
#include <sstream>

#include "registry/PlannerRegistry.h"
#include "core/Errors.h"
#include "sequence/detail/Engine.h"

namespace unbolt::sequence {

const std::vector<SequencePlannerInfo>& sequencePlanners() {
    static const std::vector<SequencePlannerInfo> list = {
        {"batch", "every remaining part each round, in parallel batches; free straight pulls first; a failed part's "
                  "slice grows, and it waits for one of its blockers to come out (unbolt's)"},
        {"random", "a random remaining part per try, the same time each (Assemble-Them-All)"},
        {"queue", "parts in a shuffled queue, a failed one to the back; fails after a pass without progress "
                  "(Assemble-Them-All)"},
        {"prog-queue", "the queue with a budget that grows by one slice per failure of the part; no pass limit "
                       "(Assemble-Them-All's progressive queue)"},
    };
    return list;
}

namespace detail {

Engine::Engine(const MultiPartAssembly& a, const SequenceOptions& o)
    : assembly(a),
      options(o),
      blocking(a),
      present(a.size(), true),
      tries(a.size(), 0),
      blockedBy(a.size()),
      rng(o.seed),
      start_(std::chrono::steady_clock::now()) {
    result.sequencePlanner = o.sequencePlanner;
    result.partPlanner = o.partPlanner;
    result.seed = o.seed;
}

bool Engine::done() const { return partsLeft() == 0; }

std::vector<std::size_t> Engine::movable() const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < present.size(); ++i)
        if (present[i] && !assembly.fixed[i]) out.push_back(i);
    return out;
}

std::size_t Engine::partsLeft() const {
    const std::size_t n = movable().size();
    const bool anyFixed = std::any_of(assembly.fixed.begin(), assembly.fixed.end(), [](bool f) { return f; });
    // Without a fixed part the last one is the base: there is nothing left to pull it out of.
    return anyFixed ? n : (n > 0 ? n - 1 : 0);
}

std::vector<std::size_t> Engine::othersOf(std::size_t part) const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < present.size(); ++i)
        if (present[i] && i != part) out.push_back(i);
    return out;
}

double Engine::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

CandidateTask Engine::task(std::size_t part, double seconds, const BlockingReport* report) const {
    CandidateTask t;
    t.part = part;
    t.others = othersOf(part);
    t.planner = options.partPlanner;
    t.seconds = std::max(1e-3, seconds);
    // Each try its own seed, a function of the sequence's seed, the part and its try count only (not of --jobs).
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint64_t v : {static_cast<std::uint64_t>(options.seed), static_cast<std::uint64_t>(part),
                            static_cast<std::uint64_t>(tries[part])}) {
        h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        h *= 1099511628211ull;
    }
    t.seed = static_cast<std::uint32_t>(h % 4294967291ull) + 1;
    if (report && options.straightPulls) {
        t.straight = report->free;
        if (t.straight.size() > 3) t.straight.resize(3);
    }
    return t;
}

std::size_t Engine::absorb(const std::vector<CandidateTask>& tasks, std::vector<CandidateResult>& results, int round) {
    std::size_t removed = 0;
    for (std::size_t k = 0; k < tasks.size(); ++k) {
        const CandidateTask& t = tasks[k];
        CandidateResult& r = results[k];
        ++tries[t.part];
        result.checks += r.checks;
        Attempt attempt{t.part, round, r.solved, r.status, r.method, r.seconds, t.seconds, r.checks, t.others.size(), {}};
        std::vector<std::size_t> now = othersOf(t.part);
        if (r.solved && done()) {
            // Everything else is out already: this part is the base that stays.
            r.solved = false;
            r.status = "not-needed";
            attempt.solved = false;
            attempt.status = r.status;
            result.attempts.push_back(std::move(attempt));
            continue;
        }
        if (r.solved && now != t.others) {
            // A part of the batch came out before it: the verdict is taken on the parts present now.
            CandidateResult again = checkStep(assembly, t.part, now, r.path);
            again.seconds = r.seconds;
            again.checks = r.checks;
            again.status = r.solved && !again.solved ? again.status : r.status;
            again.method = r.method;
            r = again;
            attempt.solved = r.solved;
            attempt.status = r.status;
        }
        if (r.solved) {
            Step step;
            step.part = t.part;
            step.round = round;
            step.present = now;
            step.blockedBy.assign(blockedBy[t.part].begin(), blockedBy[t.part].end());
            step.slice = t.seconds;
            step.result = r;
            result.steps.push_back(std::move(step));
            present[t.part] = false;
            ++removed;
        } else {
            // Blocked among the parts it was planned with (one of them may have come out in this batch since).
            std::vector<bool> planned(present.size(), false);
            for (std::size_t o : t.others) planned[o] = true;
            attempt.blockers = blocking.analyse(t.part, planned).blockers;
            blockedBy[t.part].insert(attempt.blockers.begin(), attempt.blockers.end());
        }
        result.attempts.push_back(std::move(attempt));
    }
    return removed;
}

void Engine::report(int round, std::size_t candidates, std::size_t finished) const {
    if (!options.progress) return;
    SequenceProgress p;
    p.round = round;
    p.candidates = candidates;
    p.done = finished;
    p.partsLeft = partsLeft();
    p.removed = result.steps.size();
    p.elapsed = elapsed();
    p.eta = p.removed > 0 ? p.elapsed / static_cast<double>(p.removed) * static_cast<double>(p.partsLeft) : -1.0;
    options.progress(p);
}

SequenceResult Engine::finish(const std::string& status) {
    result.success = done();
    result.status = result.success ? "success" : status;
    result.remaining.clear();
    for (std::size_t i = 0; i < present.size(); ++i)
        if (present[i]) result.remaining.push_back(i);
    result.seconds = elapsed();
    result.structuresBuilt = blocking.structuresBuilt();
    return result;
}

}  // namespace detail

namespace {

/// OMPL's console as configured, less the note that the seed is changed after random numbers were drawn: each
/// try sets its own seed before any random number generator of its problem exists, which is what reproduces it.
class SeedNoteFilter : public ompl::msg::OutputHandler {
public:
    explicit SeedNoteFilter(ompl::msg::OutputHandler* next) : next_(next) {}
    void log(const std::string& text, ompl::msg::LogLevel level, const char* filename, int line) override {
        if (text.rfind("Random number generation already started", 0) == 0) return;
        if (next_) next_->log(text, level, filename, line);
    }

private:
    ompl::msg::OutputHandler* next_;
};

void checkNoOverlap(const MultiPartAssembly& assembly, BlockingAnalysis& blocking) {
    const auto& parts = assembly.scene->parts;
    std::vector<Aabb> boxes;
    for (const auto& p : parts) boxes.push_back(p.bounds());
    for (std::size_t i = 0; i < parts.size(); ++i)
        for (std::size_t j = i + 1; j < parts.size(); ++j) {
            const Aabb& a = boxes[i];
            const Aabb& b = boxes[j];
            if ((a.min.array() > b.max.array()).any() || (b.min.array() > a.max.array()).any()) continue;
            const double depth = blocking.startDepth(i, j);
            if (depth > assembly.tolerance) {
                std::ostringstream what;
                what << "parts " << parts[i].name << " and " << parts[j].name << " already overlap by " << depth
                     << " at the assembled pose (tolerance " << assembly.tolerance << ")";
                throw InputError(assembly.label, what.str(),
                                 "fix the meshes, or pass a --penetration-tolerance above the overlap knowingly");
            }
        }
}

}  // namespace

void checkPlannerNames(const SequenceOptions& options) {
    const auto& list = sequencePlanners();
    if (std::none_of(list.begin(), list.end(), [&](const SequencePlannerInfo& s) { return s.name == options.sequencePlanner; })) {
        std::string names;
        for (const auto& s : list) names += (names.empty() ? "" : ", ") + s.name;
        throw InputError("--sequence", "unknown sequence planner \"" + options.sequencePlanner + "\"", "known: " + names);
    }
    if (!plannerRegistry().find(options.partPlanner)) plannerRegistry().create(options.partPlanner, {});  // throws
}

SequenceResult planSequence(const MultiPartAssembly& assembly, const SequenceOptions& options) {
    checkPlannerNames(options);
    if (!(options.slice > 0)) throw InputError("--slice", "must be > 0 seconds");
    if (!(options.growth >= 1)) throw InputError("--growth", "must be >= 1");
    detail::Engine engine(assembly, options);
    checkNoOverlap(assembly, engine.blocking);
    ompl::msg::OutputHandler* previous = ompl::msg::getOutputHandler();
    SeedNoteFilter filter(previous);
    ompl::msg::useOutputHandler(&filter);
    struct Restore {
        ompl::msg::OutputHandler* previous;
        ~Restore() { ompl::msg::useOutputHandler(previous); }
    } restore{previous};
    if (options.sequencePlanner == "batch") detail::runBatch(engine);
    else if (options.sequencePlanner == "random") detail::runRandom(engine);
    else detail::runQueue(engine, options.sequencePlanner == "prog-queue");
    return engine.result;
}

}  // namespace unbolt::sequence
