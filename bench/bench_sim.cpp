// sim: Bullet simulation steps per second on the heaviest built-in scene (gear-reducer), and replay speed.
#include <benchmark/benchmark.h>

#include "assets/Scenarios.h"
#include "sim/Replay.h"
#include "sim/SimWorld.h"

using namespace unbolt;

namespace {
const ExtractionProblem& gearProblem() {
    static const ExtractionProblem p = makeProblem(assets::makeScenario("gear-reducer").scene);
    return p;
}

// Steps while pushed sideways against the shaft and key (contacts every step).
void BM_StepInContact(benchmark::State& state) {
    const ExtractionProblem& p = gearProblem();
    sim::SimWorld world(p);
    const Eigen::Vector3d force(world.pushForce(), 0.3 * world.pushForce(), 0);
    world.reset(Pose{});
    std::size_t contacts = 0;
    for (auto _ : state) {
        world.step(force);
        contacts += world.contactCount();
    }
    state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["contacts/step"] = static_cast<double>(contacts) / static_cast<double>(state.iterations());
    state.counters["pieces"] = static_cast<double>(p.scene->pieceCount());
}
BENCHMARK(BM_StepInContact)->Unit(benchmark::kMicrosecond);

// Steps sliding along the shaft (the extraction direction), from the assembled pose.
void BM_StepSliding(benchmark::State& state) {
    const ExtractionProblem& p = gearProblem();
    sim::SimWorld world(p);
    const Eigen::Vector3d force(0.2 * world.pushForce(), 0, world.pushForce());
    int k = 0;
    for (auto _ : state) {
        if (k++ % 100 == 0) world.reset(Pose{});  // one frame, then start over inside the assembly
        world.step(force);
    }
    state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepSliding)->Unit(benchmark::kMicrosecond);

// One frame pushing along the reference direction from the assembled pose, on every scenario; arg 1: Bullet's
// polyhedral (face clipping) contacts on/off.
void BM_FrameScenario(benchmark::State& state) {
    const auto& info = assets::builtinScenarios().at(static_cast<std::size_t>(state.range(0)));
    const assets::Scenario s = info.make(info.defaultClearance);
    const ExtractionProblem p = makeProblem(s.scene);
    sim::SimOptions o;
    o.polyhedralContacts = state.range(1) != 0;
    sim::SimWorld world(p, o);
    const Eigen::Vector3d dir = (s.referencePath[1] - s.referencePath[0]).normalized();
    const Eigen::Vector3d force = world.pushForce() * (dir + Eigen::Vector3d(0.2, 0.1, 0)).normalized();
    for (auto _ : state) {
        world.reset(Pose{});
        benchmark::DoNotOptimize(world.frame(force));
    }
    state.SetLabel(info.name + (o.polyhedralContacts ? " polyhedral" : " gjk"));
    state.counters["steps/s"] = benchmark::Counter(100.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FrameScenario)->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7}, {1, 0}})->Unit(benchmark::kMillisecond);

// One BK-RRT / BFS frame (100 steps, recording and validating poses).
void BM_Frame(benchmark::State& state) {
    const ExtractionProblem& p = gearProblem();
    sim::SimWorld world(p);
    const Eigen::Vector3d force(0.2 * world.pushForce(), 0, world.pushForce());
    for (auto _ : state) {
        world.reset(Pose{});
        benchmark::DoNotOptimize(world.frame(force));
    }
}
BENCHMARK(BM_Frame)->Unit(benchmark::kMillisecond);

// Replay of the reference extraction (straight up the shaft).
void BM_ReplayReference(benchmark::State& state) {
    const assets::Scenario s = assets::makeScenario("gear-reducer");
    const ExtractionProblem p = makeProblem(s.scene);
    std::vector<Pose> path;
    for (const auto& t : s.referencePath) {
        Pose q;
        q.translation = t;
        path.push_back(q);
    }
    std::size_t steps = 0;
    for (auto _ : state) steps += sim::replayPath(p, path).steps;
    state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReplayReference)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
