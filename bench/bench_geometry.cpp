// The trustworthy-geometry measurements (issue 13):
//   SurfacePieces     CollisionChecker::isValid of a cube inside a 2,000-triangle open hemisphere shell, which
//                     loads as one flat piece per triangle; random poses near the wall
//   TriangleCheckPath checkPathOnTriangles on each built-in scenario's reference path (the verdict's cost)
//   ToriMotion        two interlocked tori (48 x 24 facets each, 0.5 mm play) through the assembly-folder
//                     pipeline, SE(3): 1,000 random straight motions of 1 % of L near contact, checked by
//                     unbolt's sound validator (conservative advancement), and
//   ToriFclDiscrete   the same motions checked the way OMPL.app does: FCL mesh-mesh collision at states spaced
//                     by 1 % of the space's extent (unsound: it can step over thin walls; the speed users expect)
// Run: build/bench/bench_geometry --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <ompl/base/ScopedState.h>

#include <cmath>
#include <random>

#include "assets/Scenarios.h"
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

struct Tori {
    std::shared_ptr<Scene> scene;
    ExtractionProblem problem;
    std::vector<std::pair<Pose, Pose>> motions;
    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> a, b;
    Tori() {
        // Tube radius 2, ring radius 8: interlocked rings with 0.5 mm play between the tubes at the start.
        const Mesh t0 = torus(8, 2, 48, 24, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
        const Mesh t1 = torus(8, 2, 48, 24, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                              Eigen::Vector3d(8 - 4.5, 0, 0));
        scene = loadFolder("tori", {t0}, {t1});
        ProblemOptions options;
        options.rotation = true;
        problem = makeProblem(scene, options);
        std::mt19937 rng(11);
        std::normal_distribution<double> g(0.0, 1.0);
        const double L = problem.scale, step = 0.01 * L, radius = scene->movingRadius();
        while (motions.size() < 1000) {
            Pose from;
            from.translation = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 0.15;
            if (!problem.checker->isValid(from)) continue;
            Eigen::Vector3d axis(g(rng), g(rng), g(rng));
            Eigen::Vector3d dir(g(rng), g(rng), g(rng));
            Pose to = from;
            const double angle = 0.5 * step / radius;  // half the displacement from turning, half from moving
            to.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized())) * from.rotation;
            to.translation = from.translation + 0.5 * step * dir.normalized();
            motions.emplace_back(from, to);
        }
        auto model = [](const Mesh& m) {
            auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            std::vector<fcl::Vector3d> pts(m.vertices.begin(), m.vertices.end());
            std::vector<fcl::Triangle> tris;
            for (const auto& t : m.triangles) tris.emplace_back(t[0], t[1], t[2]);
            bvh->beginModel();
            bvh->addSubModel(pts, tris);
            bvh->endModel();
            return bvh;
        };
        a = model(scene->parts[0].mesh);
        b = model(scene->parts[1].mesh);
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
    const auto q0 = t.problem.checker->queryCount();
    for (auto _ : state) {
        const auto& [a, b] = t.motions[i++ % t.motions.size()];
        t.problem.setState(s1.get(), a);
        t.problem.setState(s2.get(), b);
        valid += t.problem.si->checkMotion(s1.get(), s2.get());
    }
    state.counters["queries_per_motion"] =
        static_cast<double>(t.problem.checker->queryCount() - q0) / static_cast<double>(state.iterations());
    state.counters["valid_share"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
    state.counters["pieces"] = static_cast<double>(t.scene->pieceCount());
    state.counters["triangles"] = static_cast<double>(t.scene->parts[0].mesh.triangles.size());
}
BENCHMARK(ToriMotion)->Unit(benchmark::kMicrosecond);

void ToriFclDiscrete(benchmark::State& state) {
    const Tori& t = tori();
    const double resolution = 0.01 * t.problem.si->getStateSpace()->getMaximumExtent();
    const Eigen::Vector3d c = t.scene->rotationCenter();
    const double radius = t.scene->movingRadius();
    std::size_t i = 0, valid = 0, states = 0;
    for (auto _ : state) {
        const auto& [a, b] = t.motions[i++ % t.motions.size()];
        const double d = (b.translation - a.translation).norm() + a.rotation.angularDistance(b.rotation) * radius;
        const int n = std::max(1, static_cast<int>(std::ceil(d / resolution)));
        bool ok = true;
        for (int k = 0; k <= n && ok; ++k) {
            const double s = static_cast<double>(k) / n;
            const Eigen::Quaterniond q = a.rotation.slerp(s, b.rotation);
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.linear() = q.toRotationMatrix();
            tf.translation() = c + (1 - s) * a.translation + s * b.translation - q * c;
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            fcl::collide(t.a.get(), tf, t.b.get(), fcl::Transform3d::Identity(), request, result);
            ok = !result.isCollision();
            ++states;
        }
        valid += ok;
    }
    state.counters["states_per_motion"] = static_cast<double>(states) / static_cast<double>(state.iterations());
    state.counters["valid_share"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(ToriFclDiscrete)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
