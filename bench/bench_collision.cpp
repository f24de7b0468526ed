// Collision queries on a nut-on-bolt assembly (24 convex wedges vs a bolt, 0.1 mm clearance), random
// poses near the start. Three measurements on the same shapes and poses:
//   Checker          unbolt::CollisionChecker::isValid (AABB tree culling + GJK per candidate pair)
//   ContactPairTest  Bullet's btCollisionWorld::contactPairTest on compound shapes
//   GjkFloor         GJK alone on the AABB-overlapping pairs, precomputed outside the timing
// Run: build/bench/bench_collision --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include <random>

#include "assets/Primitives.h"
#include "core/BulletShapes.h"
#include "core/CollisionChecker.h"

using namespace unbolt;
using namespace unbolt::assets;

namespace {

struct Fixture {
    std::shared_ptr<Scene> scene;
    std::vector<Pose> poses;
    double tolerance = 0.01;
    Fixture() {
        // Nut: hex M8-style, bore apothem 4.1, 24 wedges; bolt: shank apothem 4.0 (0.1 mm clearance) + head.
        PartBuilder nut("nut");
        nut.add(tube(24, 4.1, 6.5, RadiusKind::Circumscribed, 0.0, 6.5));
        PartBuilder bolt("bolt");
        bolt.add(cylinder(24, 4.0, RadiusKind::Inscribed, -20.0, 20.0));
        bolt.add(cylinder(6, 6.5, RadiusKind::Circumscribed, -25.0, -20.0));
        scene = std::make_shared<Scene>();
        scene->name = "nut-on-bolt";
        scene->parts.push_back(nut.build());
        scene->parts.push_back(bolt.build());
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> radial(-0.15, 0.15), axial(-10.0, 10.0), angle(-0.02, 0.02);
        for (int i = 0; i < 1024; ++i) {
            Pose p;
            p.translation = {radial(rng), radial(rng), axial(rng)};
            p.rotation = Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX()) *
                         Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitY());
            poses.push_back(p);
        }
    }
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

void Checker(benchmark::State& state) {
    const Fixture& f = fixture();
    CollisionChecker checker(f.scene, f.tolerance);
    std::size_t i = 0, valid = 0;
    for (auto _ : state) {
        valid += checker.isValid(f.poses[i++ & 1023]);
    }
    state.counters["valid_share"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
    state.counters["pieces"] = static_cast<double>(f.scene->pieceCount());
}
BENCHMARK(Checker);

struct WorldSetup {
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btCollisionWorld world{&dispatcher, &broadphase, &config};
    std::vector<std::unique_ptr<btConvexHullShape>> hulls;
    btCompoundShape movingShape{true}, fixedShape{true};
    btCollisionObject moving, fixed;
    WorldSetup(const Scene& scene) {
        for (std::size_t p = 0; p < scene.parts.size(); ++p)
            for (const auto& piece : scene.parts[p].pieces) {
                hulls.push_back(detail::makeHullShape(piece.points));
                (p == 0 ? movingShape : fixedShape).addChildShape(btTransform::getIdentity(), hulls.back().get());
            }
        movingShape.setMargin(0);
        fixedShape.setMargin(0);
        moving.setCollisionShape(&movingShape);
        fixed.setCollisionShape(&fixedShape);
        world.addCollisionObject(&moving);
        world.addCollisionObject(&fixed);
    }
};

struct DepthCallback : btCollisionWorld::ContactResultCallback {
    double deepest = 0.0;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
        deepest = std::max(deepest, -static_cast<double>(cp.getDistance()));
        return 0;
    }
};

void ContactPairTest(benchmark::State& state) {
    const Fixture& f = fixture();
    WorldSetup w(*f.scene);
    const Eigen::Vector3d c = f.scene->rotationCenter();
    std::size_t i = 0, valid = 0;
    for (auto _ : state) {
        w.moving.setWorldTransform(detail::movingTransform(f.poses[i++ & 1023], c));
        DepthCallback cb;
        w.world.contactPairTest(&w.moving, &w.fixed, cb);
        valid += cb.deepest <= f.tolerance;
    }
    state.counters["valid_share"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(ContactPairTest);

void GjkFloor(benchmark::State& state) {
    const Fixture& f = fixture();
    std::vector<std::unique_ptr<btConvexHullShape>> moving, fixedShapes;
    for (const auto& piece : f.scene->parts[0].pieces) moving.push_back(detail::makeHullShape(piece.points));
    for (const auto& piece : f.scene->parts[1].pieces) fixedShapes.push_back(detail::makeHullShape(piece.points));
    const Eigen::Vector3d c = f.scene->rotationCenter();
    const btTransform id = btTransform::getIdentity();
    // Candidate pairs per pose: AABB overlap, computed before timing.
    std::vector<btTransform> tfs;
    std::vector<std::vector<std::pair<int, int>>> pairs;
    for (const auto& pose : f.poses) {
        tfs.push_back(detail::movingTransform(pose, c));
        std::vector<std::pair<int, int>> list;
        for (std::size_t m = 0; m < moving.size(); ++m) {
            btVector3 lo, hi;
            moving[m]->getAabb(tfs.back(), lo, hi);
            for (std::size_t k = 0; k < fixedShapes.size(); ++k) {
                btVector3 flo, fhi;
                fixedShapes[k]->getAabb(id, flo, fhi);
                if (TestAabbAgainstAabb2(lo, hi, flo, fhi)) list.emplace_back(static_cast<int>(m), static_cast<int>(k));
            }
        }
        pairs.push_back(std::move(list));
    }
    std::size_t i = 0, valid = 0;
    for (auto _ : state) {
        const std::size_t k = i++ & 1023;
        bool ok = true;
        for (const auto& [m, fx] : pairs[k])
            if (detail::pairDepth(*moving[m], tfs[k], *fixedShapes[fx], id) > f.tolerance) {
                ok = false;
                break;
            }
        valid += ok;
    }
    state.counters["valid_share"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(GjkFloor);

}  // namespace

BENCHMARK_MAIN();
