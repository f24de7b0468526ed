// The "disassembled" goal test (core/DisassembledGoal: GJK/EPA between the hulls of the moving and the
// fixed parts) on every built-in scenario, at three poses of its reference path: the start (hulls deep in
// each other), halfway, and the end (in the goal). Planners call it on every new tree state and the
// simplifier's goal cut a few times per path, so it bounds how fast a millisecond plan can be.
// Run: build/bench/bench_goal --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "assets/Scenarios.h"
#include "core/DisassembledGoal.h"
#include "core/Problem.h"

using namespace unbolt;

namespace {

void GoalTest(benchmark::State& state, const std::string& name, double along) {
    const auto scenario = assets::makeScenario(name);
    const ExtractionProblem problem = makeProblem(scenario.scene);
    const auto goal = problem.pdef->getGoal();
    // The pose `along` of the way down the reference path (by translation length).
    double total = 0.0;
    for (std::size_t i = 1; i < scenario.referencePath.size(); ++i)
        total += (scenario.referencePath[i] - scenario.referencePath[i - 1]).norm();
    Pose pose;
    double left = along * total;
    for (std::size_t i = 1; i < scenario.referencePath.size(); ++i) {
        const Eigen::Vector3d d = scenario.referencePath[i] - scenario.referencePath[i - 1];
        if (left <= d.norm() || i + 1 == scenario.referencePath.size()) {
            pose.translation = scenario.referencePath[i - 1] + d * std::min(1.0, left / std::max(d.norm(), 1e-300));
            break;
        }
        left -= d.norm();
    }
    ompl::base::State* st = problem.si->allocState();
    problem.setState(st, pose);
    bool satisfied = false;
    for (auto _ : state) benchmark::DoNotOptimize(satisfied = goal->isSatisfied(st));
    state.SetLabel(satisfied ? "in goal" : "not in goal");
    problem.si->freeState(st);
}

const int registered = [] {
    for (const auto& info : assets::builtinScenarios())
        for (double along : {0.0, 0.5, 1.0})
            benchmark::RegisterBenchmark(("GoalTest/" + info.name + "/" + std::to_string(along).substr(0, 3)).c_str(),
                                         [name = info.name, along](benchmark::State& s) { GoalTest(s, name, along); })
                ->Unit(benchmark::kMicrosecond);
    return 0;
}();

}  // namespace

BENCHMARK_MAIN();
