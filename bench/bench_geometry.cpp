// The trustworthy-geometry measurements (issue 13):
//   SurfacePieces     CollisionChecker::isValid of a cube inside a 2,000-triangle open hemisphere shell, which
//                     loads as one flat piece per triangle; random poses near the wall
//   TriangleCheckPath checkPathOnTriangles on each built-in scenario's reference path (the verdict's cost)
//   ToriMotion        two interlocked tori (48 x 24 facets each, 0.5 mm play) through the assembly-folder
//                     pipeline, SE(3): 1,000 random straight motions of 1 % of L from starts near contact, checked
//                     by unbolt's sound validator (conservative advancement), and
//   ToriFclDiscrete   the same motions checked the way OMPL.app (and bkpiece-fcl, rrtconnect-fcl) does: OMPL's
//                     DiscreteMotionValidator at OMPL's default resolution on FCL mesh-mesh collision of the
//                     triangles (unsound: it can step over thin walls; the speed users expect).
//                     Every start is valid for both checks (no triangle touches), as a tree node of either planner
//                     is; both report the share of motions each check accepts and where their verdicts differ.
// Run: build/bench/bench_geometry --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <cmath>
#include <random>

#include "assets/Scenarios.h"
#include "baselines/FclReference.h"
#include "core/AssemblyFolder.h"
#include "core/CollisionChecker.h"
#include "core/MeshIO.h"
#include "core/PathCheck.h"
#include "core/Problem.h"

using namespace unbolt;
namespace fs = std::filesystem;

namespace {

Mesh torus(double R, double r, int n, int m, const Eigen::Matrix3d& rot, const Eigen::Vector3d& at) {
    Mesh t;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
            const Eigen::Vector3d p((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
            t.vertices.push_back(rot * p + at);
        }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            const int a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
            t.triangles.push_back({a, b, c});
            t.triangles.push_back({a, c, d});
        }
    return t;
}


std::shared_ptr<Scene> loadFolder(const std::string& name, const std::vector<Mesh>& moving, const std::vector<Mesh>& fixed) {
    const fs::path dir = fs::temp_directory_path() / ("unbolt-bench-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    writeObj(moving, dir / "0.obj");
    writeObj(fixed, dir / "1.obj");
    LoadOptions options;
    options.cacheNextToMesh = false;
    return loadAssembly(dir, options);
}

void SurfacePieces(benchmark::State& state) {
    static const auto scene = [] {
        Mesh shell;  // 40 x 25 quads = 2,000 triangles, open at the rim
        const int n = 40, m = 25;
        for (int j = 0; j <= m; ++j)
            for (int i = 0; i < n; ++i) {
                const double th = 0.5 * M_PI * j / (m + 0.5), ph = 2 * M_PI * i / n;
                shell.vertices.emplace_back(10 * std::cos(th) * std::cos(ph), 10 * std::cos(th) * std::sin(ph), -10 * std::sin(th));
            }
        for (int j = 0; j < m; ++j)
            for (int i = 0; i < n; ++i) {
                const int a = j * n + i, b = j * n + (i + 1) % n, c = (j + 1) * n + i, d = (j + 1) * n + (i + 1) % n;
                shell.triangles.push_back({a, b, d});
                shell.triangles.push_back({a, d, c});
            }
        return loadFolder("surface", {boxMesh({-2, -2, -8}, {2, 2, -4})}, {shell});
    }();
    CollisionChecker checker(scene, 1e-3);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-2.5, 2.5);
    std::vector<Pose> poses(1024);
    for (auto& p : poses) p.translation = {u(rng), u(rng), u(rng) - 1.0};
    std::size_t i = 0, valid = 0;
    for (auto _ : state) valid += checker.isValid(poses[i++ & 1023]);
    state.counters["pieces"] = static_cast<double>(scene->parts[1].pieces.size());
    state.counters["valid_share"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(SurfacePieces)->Unit(benchmark::kMicrosecond);

void TriangleCheckPath(benchmark::State& state) {
    const auto& info = assets::builtinScenarios()[static_cast<std::size_t>(state.range(0))];
    const assets::Scenario scenario = assets::makeScenario(info.name);
    const ExtractionProblem problem = makeProblem(scenario.scene);
    std::vector<Pose> path;
    for (const auto& t : scenario.referencePath) {
        Pose p;
        p.translation = t;
        path.push_back(p);
    }
    PathCheckResult r;
    for (auto _ : state) r = checkPathOnTriangles(problem, path);
    state.SetLabel(info.name + (r.valid ? " valid" : " INVALID"));
    state.counters["poses"] = static_cast<double>(r.posesChecked);
}
BENCHMARK(TriangleCheckPath)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);

/// OMPL.app's motion check as bkpiece-fcl and rrtconnect-fcl run it: a fresh SE(3) space of the problem's bounds
/// at OMPL's default resolution (1 % of its maximum extent), FCL mesh-mesh validity of the original triangles
/// (baselines::FclMeshChecker), OMPL's DiscreteMotionValidator (s1 assumed valid, s2 first, then the states
/// between by bisection). Counts the states it checks.
class FclValidity : public ompl::base::StateValidityChecker {
public:
    FclValidity(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene)
        : ompl::base::StateValidityChecker(si), checker_(std::move(scene)) {}
    bool isValid(const ompl::base::State* state) const override {
        ++states;
        return si_->satisfiesBounds(state) && !checker_.collides(poseFromState(state, true));
    }
    bool collides(const Pose& pose) const { return checker_.collides(pose); }
    mutable std::uint64_t states = 0;

private:
    baselines::FclMeshChecker checker_;
};

struct Tori {
    std::shared_ptr<Scene> scene;
    ExtractionProblem problem;
    ompl::base::SpaceInformationPtr fclSi;
    std::shared_ptr<FclValidity> fcl;
    std::vector<std::pair<Pose, Pose>> motions;
    std::vector<char> unboltValid, fclValid;  // each motion's verdict by each check (the cross-tab counters)
    double queriesPerMotion = 0, statesPerMotion = 0;  // over one pass of the 1,000 motions
    Tori() {
        // Tube radius 2, ring radius 8: interlocked rings with 0.5 mm play between the tubes at the start.
        const Mesh t0 = torus(8, 2, 48, 24, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
        const Mesh t1 = torus(8, 2, 48, 24, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                              Eigen::Vector3d(8 - 4.5, 0, 0));
        scene = loadFolder("tori", {t0}, {t1});
        ProblemOptions options;
        options.rotation = true;
        problem = makeProblem(scene, options);
        auto space = std::make_shared<ompl::base::SE3StateSpace>();
        space->setBounds(problem.si->getStateSpace()->as<ompl::base::SE3StateSpace>()->getBounds());
        fclSi = std::make_shared<ompl::base::SpaceInformation>(space);
        fcl = std::make_shared<FclValidity>(fclSi, scene);
        fclSi->setStateValidityChecker(fcl);
        fclSi->setup();  // OMPL's defaults: resolution 0.01, DiscreteMotionValidator
        std::mt19937 rng(11);
        std::normal_distribution<double> g(0.0, 1.0);
        const double L = problem.scale, step = 0.01 * L, radius = scene->movingRadius();
        while (motions.size() < 1000) {
            Pose from;
            from.translation = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 0.15;
            // A start both checks accept, as a tree node of either planner would be: no triangle touches (FCL),
            // hence no piece pair penetrates either.
            if (fcl->collides(from) || !problem.checker->isValid(from)) continue;
            Eigen::Vector3d axis(g(rng), g(rng), g(rng));
            Eigen::Vector3d dir(g(rng), g(rng), g(rng));
            Pose to = from;
            const double angle = 0.5 * step / radius;  // half the displacement from turning, half from moving
            to.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized())) * from.rotation;
            to.translation = from.translation + 0.5 * step * dir.normalized();
            motions.emplace_back(from, to);
        }
        ompl::base::ScopedState<> s1(problem.si), s2(problem.si), f1(fclSi), f2(fclSi);
        const auto q0 = problem.checker->queryCount();
        const auto n0 = fcl->states;
        for (const auto& [a, b] : motions) {
            problem.setState(s1.get(), a);
            problem.setState(s2.get(), b);
            unboltValid.push_back(problem.si->checkMotion(s1.get(), s2.get()));
            setFclState(f1.get(), a);
            setFclState(f2.get(), b);
            fclValid.push_back(fclSi->checkMotion(f1.get(), f2.get()));
        }
        queriesPerMotion = static_cast<double>(problem.checker->queryCount() - q0) / static_cast<double>(motions.size());
        statesPerMotion = static_cast<double>(fcl->states - n0) / static_cast<double>(motions.size());
    }
    void setFclState(ompl::base::State* state, const Pose& pose) const {
        auto* s = state->as<ompl::base::SE3StateSpace::StateType>();
        s->setXYZ(pose.translation.x(), pose.translation.y(), pose.translation.z());
        s->rotation().x = pose.rotation.x();
        s->rotation().y = pose.rotation.y();
        s->rotation().z = pose.rotation.z();
        s->rotation().w = pose.rotation.w();
    }
    /// The share of motions with the verdicts (unbolt, fcl).
    double share(bool u, bool f) const {
        std::size_t n = 0;
        for (std::size_t i = 0; i < motions.size(); ++i) n += (unboltValid[i] != 0) == u && (fclValid[i] != 0) == f;
        return static_cast<double>(n) / static_cast<double>(motions.size());
    }
    /// The counters both benchmarks report: how the two checks' verdicts on these motions compare (queries and states
    /// per motion are counted over one pass of all 1,000, the valid share over the timed ones).
    void crossTab(benchmark::State& state) const {
        state.counters["both_valid"] = share(true, true);
        state.counters["only_unbolt_valid"] = share(true, false);
        state.counters["only_fcl_valid"] = share(false, true);
    }
};
const Tori& tori() {
    static const Tori t;
    return t;
}

void ToriMotion(benchmark::State& state) {
    const Tori& t = tori();
    ompl::base::ScopedState<> s1(t.problem.si), s2(t.problem.si);
    std::size_t i = 0, valid = 0;
    for (auto _ : state) {
        const auto& [a, b] = t.motions[i++ % t.motions.size()];
        t.problem.setState(s1.get(), a);
        t.problem.setState(s2.get(), b);
        valid += t.problem.si->checkMotion(s1.get(), s2.get());
    }
    state.counters["queries_per_motion"] = t.queriesPerMotion;
    state.counters["valid_share"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
    state.counters["pieces"] = static_cast<double>(t.scene->pieceCount());
    state.counters["triangles"] = static_cast<double>(t.scene->parts[0].mesh.triangles.size());
    t.crossTab(state);
}
BENCHMARK(ToriMotion)->Unit(benchmark::kMicrosecond);

void ToriFclDiscrete(benchmark::State& state) {
    const Tori& t = tori();
    ompl::base::ScopedState<> s1(t.fclSi), s2(t.fclSi);
    std::size_t i = 0, valid = 0;
    for (auto _ : state) {
        const auto& [a, b] = t.motions[i++ % t.motions.size()];
        t.setFclState(s1.get(), a);
        t.setFclState(s2.get(), b);
        valid += t.fclSi->checkMotion(s1.get(), s2.get());
    }
    state.counters["states_per_motion"] = t.statesPerMotion;
    state.counters["valid_share"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
    t.crossTab(state);
}
BENCHMARK(ToriFclDiscrete)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
