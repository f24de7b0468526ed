#include "sequence/Candidate.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "registry/PlannerRegistry.h"
#include "core/Errors.h"
#include "sequence/StepCheck.h"

namespace unbolt::sequence {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool passes(const CandidateResult& r) {
    return r.pieces.valid && r.pieces.endsInGoal && r.triangles.valid && r.triangles.endsInGoal;
}

/// The final check of `path` (pieces, then triangles, over the parts near it); sets solved and, on failure, the
/// status; adds the check's collision queries.
void finalCheck(const MultiPartAssembly& assembly, std::size_t part, const std::vector<std::size_t>& others,
                const std::vector<Pose>& path, CandidateResult& r) {
    const StepVerdict v = checkStepPath(assembly, part, others, path);
    r.pieces = v.pieces;
    r.triangles = v.triangles;
    r.rotationCenter = v.rotationCenter;
    r.checks += v.checks;
    r.solved = passes(r);
    if (r.solved) return;
    const bool pieces = r.pieces.valid && r.pieces.endsInGoal;
    const PathCheckResult& failed = pieces ? r.triangles : r.pieces;
    r.status = std::string(failed.valid ? "path-does-not-end-disassembled" : "path-collides") + "-on-" +
               (pieces ? "triangles" : "pieces");
}

ProblemOptions problemOptions(const MultiPartAssembly& assembly) {
    ProblemOptions options;
    options.rotation = assembly.rotation;
    options.penetrationTolerance = assembly.tolerance;
    return options;
}

}  // namespace

ExtractionProblem stepProblem(const MultiPartAssembly& assembly, std::size_t part, const std::vector<std::size_t>& others) {
    return makeProblem(subScene(*assembly.scene, part, others), problemOptions(assembly));
}

CandidateResult checkStep(const MultiPartAssembly& assembly, std::size_t part, const std::vector<std::size_t>& others,
                          const std::vector<Pose>& path) {
    CandidateResult r;
    r.part = part;
    r.path = path;
    finalCheck(assembly, part, others, path, r);
    return r;
}

namespace {

/// The part planner on the problem over every present part (it may search the whole of the assembly's bounds).
void planWithPlanner(const MultiPartAssembly& assembly, const CandidateTask& task, CandidateResult& r) {
    r.method = task.planner;
    const ExtractionProblem problem = stepProblem(assembly, task.part, task.others);
    r.rotationCenter = problem.scene->rotationCenter();
    const std::uint64_t before = problem.checker->queryCount();
    if (problem.startStatus == StartStatus::Penetrating) {
        r.status = "invalid-start";
    } else if (problem.startStatus == StartStatus::AlreadySeparated) {
        r.method = "none";
        r.status = "already-separated";
        r.path = {Pose{}};
    } else {
        PlannerContext context{problem.si, problem.scale, &problem};
        ompl::base::PlannerPtr planner = plannerRegistry().create(task.planner, context);
        planner->setProblemDefinition(problem.pdef);
        planner->setup();
        const ompl::base::PlannerTerminationCondition ptc = ompl::base::timedPlannerTerminationCondition(task.seconds);
        problem.setStop([&ptc] { return ptc(); });
        const ompl::base::PlannerStatus status = planner->solve(ptc);
        problem.setStop({});
        r.status = status.asString();
        if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
            r.path = posesOf(problem, problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates());
    }
    r.checks += problem.checker->queryCount() - before;
}

}  // namespace

CandidateResult planCandidate(const MultiPartAssembly& assembly, const CandidateTask& task) {
    const auto t0 = Clock::now();
    CandidateResult r;
    r.part = task.part;
    ompl::RNG::setSeed(task.seed);  // before any RNG of this candidate exists: the seed reproduces it
    r.rotationCenter = assembly.centers.at(task.part);
    // The straight pulls first: each is decided by the final check alone (over the parts near it), so a part
    // that comes out by one never builds the problem over every present part.
    for (const FreePull& pull : task.straight) {
        Pose end;
        end.translation = pull.length * pull.direction;
        CandidateResult tried = r;
        tried.path = {Pose{}, end};
        finalCheck(assembly, task.part, task.others, tried.path, tried);
        r.checks = tried.checks;
        if (tried.solved) {
            r = tried;
            r.method = "straight-pull";
            r.status = "straight-pull";
            break;
        }
    }
    if (!r.solved && !task.usePlanner) {
        r.method = "straight-pull";
        r.status = "straight-pulls-failed";
    } else if (!r.solved) {
        planWithPlanner(assembly, task, r);
        if (!r.path.empty()) {
            const std::string status = r.status;
            finalCheck(assembly, task.part, task.others, r.path, r);
            if (r.solved) r.status = status;
        }
    }
    r.seconds = since(t0);
    return r;
}

namespace {

// A result travels from a worker process to the parent as text (full precision).
void writeResult(std::ostream& out, const CandidateResult& r) {
    out.precision(17);
    out << r.solved << ' ' << r.seconds << ' ' << r.checks << '\n' << r.status << '\n' << r.method << '\n';
    out << r.rotationCenter.x() << ' ' << r.rotationCenter.y() << ' ' << r.rotationCenter.z() << '\n';
    for (const PathCheckResult* c : {&r.pieces, &r.triangles})
        out << c->valid << ' ' << c->firstInvalidSegment << ' ' << c->maxDepth << ' ' << c->endsInGoal << ' '
            << c->posesChecked << '\n';
    out << r.path.size() << '\n';
    for (const Pose& p : r.path)
        out << p.translation.x() << ' ' << p.translation.y() << ' ' << p.translation.z() << ' ' << p.rotation.x()
            << ' ' << p.rotation.y() << ' ' << p.rotation.z() << ' ' << p.rotation.w() << '\n';
}

bool readResult(std::istream& in, CandidateResult& r) {
    in >> r.solved >> r.seconds >> r.checks;
    in.ignore(1);
    std::getline(in, r.status);
    std::getline(in, r.method);
    in >> r.rotationCenter.x() >> r.rotationCenter.y() >> r.rotationCenter.z();
    for (PathCheckResult* c : {&r.pieces, &r.triangles})
        in >> c->valid >> c->firstInvalidSegment >> c->maxDepth >> c->endsInGoal >> c->posesChecked;
    std::size_t n = 0;
    in >> n;
    r.path.resize(n);
    for (Pose& p : r.path) {
        double x, y, z, qx, qy, qz, qw;
        in >> x >> y >> z >> qx >> qy >> qz >> qw;
        p.translation = {x, y, z};
        p.rotation = Eigen::Quaterniond(qw, qx, qy, qz);
    }
    return static_cast<bool>(in);
}

CandidateResult planSafely(const MultiPartAssembly& assembly, const CandidateTask& task) {
    try {
        return planCandidate(assembly, task);
    } catch (const std::exception& e) {
        CandidateResult r;
        r.part = task.part;
        r.status = std::string("error: ") + e.what();
        return r;
    }
}

}  // namespace

std::vector<CandidateResult> runCandidates(const MultiPartAssembly& assembly, const std::vector<CandidateTask>& tasks,
                                           int jobs, const std::function<void(std::size_t)>& done,
                                           double secondsLeft) {
    const auto t0 = Clock::now();
    std::vector<CandidateResult> results(tasks.size());
    // The task as it starts now: its slice cut to what the sequence has left; false when nothing is left.
    auto starting = [&](std::size_t i, CandidateTask& t) {
        t = tasks[i];
        const double left = secondsLeft - since(t0);
        if (left <= 0) {
            results[i].part = t.part;
            results[i].status = "sequence-time-limit";
            return false;
        }
        t.seconds = std::min(t.seconds, left);
        return true;
    };
    CandidateTask task;
    if (jobs <= 1 || tasks.size() <= 1) {
        for (std::size_t i = 0; i < tasks.size(); ++i) {
            if (starting(i, task)) results[i] = planSafely(assembly, task);
            if (done) done(i);
        }
        return results;
    }
    char dirTemplate[] = "/tmp/unbolt-sequence-XXXXXX";
    const char* dir = ::mkdtemp(dirTemplate);
    if (!dir) throw std::runtime_error("cannot create a temporary folder for the worker processes");
    auto fileOf = [&](std::size_t i) { return std::string(dir) + "/" + std::to_string(i) + ".txt"; };
    std::vector<std::pair<pid_t, std::size_t>> running;
    std::size_t next = 0;
    while (next < tasks.size() || !running.empty()) {
        while (next < tasks.size() && static_cast<int>(running.size()) < jobs) {
            if (!starting(next, task)) {
                if (done) done(next);
                ++next;
                continue;
            }
            std::fflush(stdout);
            std::fflush(stderr);
            const pid_t pid = ::fork();
            if (pid < 0) throw std::runtime_error("fork failed");
            if (pid == 0) {
                const CandidateResult r = planSafely(assembly, task);
                {
                    std::ofstream out(fileOf(next));
                    writeResult(out, r);
                }
                std::_Exit(0);
            }
            running.push_back({pid, next++});
        }
        bool reaped = false;
        for (auto it = running.begin(); it != running.end();) {
            int wstatus = 0;
            if (::waitpid(it->first, &wstatus, WNOHANG) != it->first) {
                ++it;
                continue;
            }
            const std::size_t i = it->second;
            CandidateResult& r = results[i];
            std::ifstream in(fileOf(i));
            if (!in || !readResult(in, r)) {
                r = CandidateResult{};
                r.status = "worker-failed";
            }
            r.part = tasks[i].part;
            std::remove(fileOf(i).c_str());
            it = running.erase(it);
            reaped = true;
            if (done) done(i);
        }
        if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ::rmdir(dir);
    return results;
}

}  // namespace unbolt::sequence
