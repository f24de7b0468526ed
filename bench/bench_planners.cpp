// MabRrt (mabrrt), MabRrt with the paper's settings (mabrrt-paper) and OMPL's RRT on the analytic
// peg-in-bore (clearance 0.05 mm, bore 30 mm).
// Each repetition is one seed; Google Benchmark's median aggregate is the median time to
// solve (unsolved runs count the full time limit). Counters: solved share, state validity
// checks, and the share of MabRrt's time spent outside collision checking (state checks
// x the per-check cost calibrated in a tight loop; a clock around every analytic check
// would cost more than the check itself).
//
//   bench_planners --benchmark_repetitions=10 [--time-limit=10]

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "planners/MabRrt.h"

namespace ob = ompl::base;

namespace {

// The published algorithm, constructible from a SpaceInformation like the others.
struct MabRrtPaper : unbolt::planners::MabRrt {
    explicit MabRrtPaper(const ob::SpaceInformationPtr& si)
        : MabRrt(si, unbolt::planners::MabRrtParams::paper(), "MabRrtPaper") {}
};

double gTimeLimit = 10.0;
constexpr double kClearance = 0.05;
constexpr double kDepth = 30.0;
std::size_t gChecks = 0;  // state validity checks (single-threaded benchmark)

bool boreFree(const ob::State* s) {
    ++gChecks;
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    if (v[2] >= kDepth) return true;
    if (v[2] < 0.0) return false;
    return v[0] * v[0] + v[1] * v[1] <= kClearance * kClearance;
}

class OutOfBore : public ob::GoalRegion {
public:
    explicit OutOfBore(const ob::SpaceInformationPtr& si) : ob::GoalRegion(si) { setThreshold(1e-12); }
    double distanceGoal(const ob::State* s) const override {
        return std::max(0.0, kDepth - s->as<ob::RealVectorStateSpace::StateType>()->values[2]);
    }
};

struct Problem {
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
};

Problem makeBore() {
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds b(3);
    b.setLow(-20.0);
    b.setHigh(20.0);
    b.setLow(2, -10.0);
    b.setHigh(2, 60.0);
    space->setBounds(b);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(boreFree);
    si->setStateValidityCheckingResolution(0.2 * kClearance / space->getMaximumExtent());
    si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space);
    start = std::vector<double>{0.0, 0.0, 0.0};
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<OutOfBore>(si));
    return {si, pdef};
}

double secondsPerCheck() {
    static const double cost = [] {
        Problem p = makeBore();
        ob::ScopedState<> s(p.si->getStateSpace());
        const std::size_t n = 2000000;
        std::size_t valid = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < n; ++i) {
            s[2] = static_cast<double>(i % 600) * 0.1 - 10.0;
            valid += p.si->isValid(s.get());
        }
        benchmark::DoNotOptimize(valid);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
    }();
    return cost;
}

template <class PlannerT>
void solveBore(benchmark::State& state) {
    static std::uint_fast32_t seed = 0;
    double solved = 0.0, checks = 0.0, outside = 0.0;
    for (auto _ : state) {
        ++seed;
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
        Problem p = makeBore();
        auto planner = std::make_shared<PlannerT>(p.si);
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        gChecks = 0;
        const auto t0 = std::chrono::steady_clock::now();
        const auto status = static_cast<ob::Planner&>(*planner).solve(gTimeLimit);
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        state.SetIterationTime(elapsed);
        solved += status == ob::PlannerStatus::EXACT_SOLUTION ? 1.0 : 0.0;
        checks += static_cast<double>(gChecks);
        outside += elapsed > 0.0 ? std::max(0.0, 1.0 - static_cast<double>(gChecks) * secondsPerCheck() / elapsed) : 0.0;
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["solved"] = solved / n;
    state.counters["state_checks"] = checks / n;
    state.counters["outside_cc_share"] = outside / n;
}

}  // namespace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--time-limit=", 13) == 0) gTimeLimit = std::atof(argv[i] + 13);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    benchmark::Initialize(&argc, argv);
    benchmark::RegisterBenchmark("bore/MabRrt", solveBore<unbolt::planners::MabRrt>)
        ->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("bore/MabRrtPaper", solveBore<MabRrtPaper>)
        ->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("bore/RRT", solveBore<ompl::geometric::RRT>)
        ->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
