// Planning time alone, in one process: each scenario x planner solved --runs times (one seeded sequence, each run a
// fresh problem), printed as the median, the slowest and the collision queries of the solved runs. No re-validation,
// no simplification: the loop to profile (`perf record bench_solve ...`) when a planner's time is the question.
//   bench_solve --scenarios key-lock,l-bracket [--planners mabrrt,matevec-trrt] [--runs 20] [--time-limit 10] [--each]
// --each also prints every run (to stderr): the process's first solve is the cold one (code and data not yet in
// the caches: the same instructions, more time), as in `unbolt bench`, whose every run is a fresh process.
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "assets/Scenarios.h"
#include "registry/PlannerRegistry.h"
#include "core/Problem.h"

using namespace unbolt;

namespace {

std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream in(list);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> scenarios{"key-lock", "l-bracket"}, planners{"mabrrt"};
    int runs = 20;
    double timeLimit = 10.0;
    bool each = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::printf(
                "usage: bench_solve [--scenarios a,b|all] [--planners x,y] [--runs N] [--time-limit S] [--each]\n"
                "Median and slowest planning time of the solved runs (one seeded sequence), in one process.\n"
                "--each: every run's time and queries too, on stderr (the first one is the cold solve).\n");
            return 0;
        }
        if (a == "--each") {
            each = true;
            continue;
        }
        if (i + 1 >= argc) {
            std::fprintf(stderr, "%s needs a value (see --help)\n", a.c_str());
            return 2;
        }
        const std::string v = argv[++i];
        if (a == "--scenarios") scenarios = split(v);
        else if (a == "--planners") planners = split(v);
        else if (a == "--runs") runs = std::max(1, std::atoi(v.c_str()));
        else if (a == "--time-limit") timeLimit = std::atof(v.c_str());
        else {
            std::fprintf(stderr, "unknown option %s (see --help)\n", a.c_str());
            return 2;
        }
    }
    if (scenarios.size() == 1 && scenarios[0] == "all") {
        scenarios.clear();
        for (const auto& info : assets::builtinScenarios()) scenarios.push_back(info.name);
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);  // once per process (OMPL refuses later changes): the runs are one fixed sequence
    std::printf("%-14s %-14s %7s %11s %11s %11s\n", "scenario", "planner", "solved", "median_ms", "max_ms", "queries");
    for (const std::string& name : scenarios) {
        const assets::Scenario scenario = assets::makeScenario(name);
        for (const std::string& plannerName : planners) {
            std::vector<double> ms, queries;
            for (int run = 1; run <= runs; ++run) {
                ProblemOptions options;
                options.rotation = scenario.scene->rotationAllowed;
                const ExtractionProblem problem = makeProblem(scenario.scene, options);
                PlannerContext context{problem.si, problem.scale, &problem};
                auto planner = plannerRegistry().create(plannerName, context);
                planner->setProblemDefinition(problem.pdef);
                planner->setup();
                const std::uint64_t from = problem.checker->queryCount();
                const auto t0 = std::chrono::steady_clock::now();
                const auto status = planner->solve(ompl::base::timedPlannerTerminationCondition(timeLimit));
                const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                if (each)
                    std::fprintf(stderr, "run %d %s %s: %s, %.4f ms, %llu queries\n", run, name.c_str(),
                                 plannerName.c_str(), status.asString().c_str(), 1e3 * s,
                                 static_cast<unsigned long long>(problem.checker->queryCount() - from));
                if (status != ompl::base::PlannerStatus::EXACT_SOLUTION) continue;
                ms.push_back(1e3 * s);
                queries.push_back(static_cast<double>(problem.checker->queryCount() - from));
            }
            std::printf("%-14s %-14s %3zu/%-3d %11.4g %11.4g %11.0f\n", name.c_str(), plannerName.c_str(), ms.size(),
                        runs, quantile(ms, 0.5), quantile(ms, 1.0), quantile(queries, 0.5));
            std::fflush(stdout);
        }
    }
    return 0;
}
