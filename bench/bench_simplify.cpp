// Path simplification on the 8 built-in scenarios: per scenario, the median final
// path length against the scenario's reference path, and the median simplification time against the
// planning time. The runs follow one seeded random sequence, each under a collision-check budget, simplifies as
// `unbolt plan` does (core/PathQuality, budget 0.1 x the time limit) and keeps the simplified path only
// if it passes checkPath and is no longer.
//
//   bench_simplify [--planner mabrrt] [--runs 5] [--time-limit 60] [--max-checks 2000000]
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "assets/Scenarios.h"
#include "registry/PlannerRegistry.h"
#include "core/PathCheck.h"
#include "core/PathQuality.h"

using namespace unbolt;

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
    std::string plannerName = "mabrrt";
    int runs = 5;
    double timeLimit = 60.0;
    long maxChecks = 2000000;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--planner")) plannerName = argv[i + 1];
        else if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--time-limit")) timeLimit = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--max-checks")) maxChecks = std::atol(argv[i + 1]);
        else {
            std::fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);  // once per process (OMPL refuses later changes): the runs are one fixed sequence
    std::printf("%-14s %6s %9s %9s %9s %9s %7s %9s %9s %7s %6s\n", "scenario", "solved", "reference", "raw", "final",
                "final/ref", "states", "plan_s", "simpl_s", "simp/pl", "kept");
    for (const auto& info : assets::builtinScenarios()) {
        if (info.rotationRequired) continue;  // planned in SE(3); the translation scenarios are measured here
        const assets::Scenario scenario = info.make(info.defaultClearance);
        const double reference = assets::pathLength(scenario.referencePath);
        std::vector<double> raw, final, planS, simplifyS, ratioTime, states;
        int solved = 0, kept = 0;
        for (int run = 0; run < runs; ++run) {
            const ExtractionProblem problem = makeProblem(scenario.scene);
            PlannerContext context{problem.si, problem.scale, &problem};
            auto planner = plannerRegistry().create(plannerName, context);
            planner->setProblemDefinition(problem.pdef);
            planner->setup();
            const auto* checker = problem.checker.get();
            const std::uint64_t from = checker->queryCount();
            const auto budget = static_cast<std::uint64_t>(maxChecks);
            const auto ptc = ompl::base::plannerOrTerminationCondition(
                ompl::base::timedPlannerTerminationCondition(timeLimit),
                ompl::base::PlannerTerminationCondition([=] { return checker->queryCount() - from >= budget; }));
            const auto t0 = std::chrono::steady_clock::now();
            const auto status = planner->solve(ptc);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (status != ompl::base::PlannerStatus::EXACT_SOLUTION) continue;
            ompl::geometric::PathGeometric path(*problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
            const std::vector<Pose> rawPoses = posesOf(problem, path.getStates());
            const PathCheckResult rawCheck = checkPath(problem, rawPoses);
            if (!(rawCheck.valid && rawCheck.endsInGoal)) continue;
            ++solved;
            SimplifyOptions options;
            options.timeLimit = kSimplifyTimeFraction * timeLimit;
            const std::uint64_t simplifyFrom = checker->queryCount();
            options.stop = [=] { return checker->queryCount() - simplifyFrom >= budget; };
            const SimplifyStats stats = simplifyPath(problem.si, problem.pdef->getGoal(), path, options);
            const std::vector<Pose> poses = posesOf(problem, path.getStates());
            const PathCheckResult check = checkPath(problem, poses);
            const bool keep = check.valid && check.endsInGoal && translationLength(poses) <= translationLength(rawPoses);
            kept += keep;
            raw.push_back(translationLength(rawPoses));
            final.push_back(translationLength(keep ? poses : rawPoses));
            states.push_back(static_cast<double>(keep ? poses.size() : rawPoses.size()));
            planS.push_back(seconds);
            simplifyS.push_back(stats.seconds);
            ratioTime.push_back(stats.seconds / std::max(seconds, 1e-9));
        }
        std::printf("%-14s %3d/%-2d %9.4g %9.4g %9.4g %9.3f %7.0f %9.3g %9.3g %7.3f %3d/%-2d\n", info.name.c_str(), solved,
                    runs, reference, median(raw), median(final), median(final) / reference, median(states),
                    median(planS), median(simplifyS), median(ratioTime), kept, solved);
        std::fflush(stdout);
    }
    std::printf("(medians over the solved runs; simp/pl: median of simplification time / planning time per run)\n");
    return 0;
}
