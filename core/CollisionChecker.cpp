#include "core/CollisionChecker.h"

#include <BulletCollision/BroadphaseCollision/btDbvt.h>

#include <limits>

#include "core/BulletShapes.h"
#include "core/Errors.h"

namespace unbolt {

using detail::makeHullShape;
using detail::toBt;

struct CollisionChecker::Impl {
    std::vector<std::unique_ptr<btConvexHullShape>> moving;  // pieces in assembled coordinates
    std::vector<std::unique_ptr<btConvexHullShape>> fixed;   // pieces in world coordinates
    btDbvt fixedTree;                                        // leaves carry the index into `fixed`
    Eigen::Vector3d center;
    btTransform identity = btTransform::getIdentity();

    ~Impl() { fixedTree.clear(); }

    /// Visits every (moving piece, fixed piece) pair whose AABBs overlap after growing by `grow`.
    /// `visit(movingShape, fixedShape)` returns false to stop early. Returns false if stopped.
    template <typename Visit>
    bool forEachCandidate(const btTransform& tf, double grow, Visit&& visit) const {
        thread_local btNodeStack stack;
        struct Collector : btDbvt::ICollide {
            std::vector<int>* hits;
            void Process(const btDbvtNode* leaf) override {
                hits->push_back(static_cast<int>(reinterpret_cast<std::intptr_t>(leaf->data)));
            }
        };
        thread_local std::vector<int> hits;
        Collector collector;
        collector.hits = &hits;
        const btVector3 margin(grow, grow, grow);
        for (const auto& shape : moving) {
            btVector3 lo, hi;
            shape->getAabb(tf, lo, hi);
            hits.clear();
            fixedTree.collideTVNoStackAlloc(fixedTree.m_root, btDbvtVolume::FromMM(lo - margin, hi + margin), stack,
                                            collector);
            for (int index : hits)
                if (!visit(*shape, *fixed[index])) return false;
        }
        return true;
    }
};

using detail::pairDepth;

CollisionChecker::CollisionChecker(std::shared_ptr<const Scene> scene, double penetrationTolerance)
    : scene_(std::move(scene)), tolerance_(penetrationTolerance), impl_(std::make_unique<Impl>()) {
    if (!scene_) throw InputError("collision checker", "no scene given");
    if (!(tolerance_ > 0) || !std::isfinite(tolerance_))
        throw InputError("penetration tolerance", "must be a positive finite number, got " + std::to_string(tolerance_),
                         "pass a value > 0 (scene units)");
    scene_->validate();
    impl_->center = scene_->rotationCenter();
    for (const auto& piece : scene_->moving().pieces) impl_->moving.push_back(makeHullShape(piece.points));
    for (std::size_t i = 1; i < scene_->parts.size(); ++i)
        for (const auto& piece : scene_->parts[i].pieces) {
            auto shape = makeHullShape(piece.points);
            btVector3 lo, hi;
            shape->getAabb(impl_->identity, lo, hi);
            const auto index = static_cast<std::intptr_t>(impl_->fixed.size());
            impl_->fixedTree.insert(btDbvtVolume::FromMM(lo, hi), reinterpret_cast<void*>(index));
            impl_->fixed.push_back(std::move(shape));
        }
    impl_->fixedTree.optimizeTopDown();
}

CollisionChecker::~CollisionChecker() = default;

bool CollisionChecker::isValid(const Pose& pose) const {
    queries_.fetch_add(1, std::memory_order_relaxed);
    const btTransform tf = detail::movingTransform(pose, impl_->center);
    return impl_->forEachCandidate(tf, 0.0, [&](const btConvexShape& m, const btConvexShape& f) {
        return pairDepth(m, tf, f, impl_->identity) <= tolerance_;
    });
}

double CollisionChecker::penetrationDepth(const Pose& pose) const {
    queries_.fetch_add(1, std::memory_order_relaxed);
    const btTransform tf = detail::movingTransform(pose, impl_->center);
    double deepest = 0.0;
    impl_->forEachCandidate(tf, 0.0, [&](const btConvexShape& m, const btConvexShape& f) {
        deepest = std::max(deepest, pairDepth(m, tf, f, impl_->identity));
        return true;
    });
    return deepest;
}

namespace {
/// Smallest signed distance over candidate pairs within `searchRadius`; stops early when a pair
/// penetrates deeper than `stopDepth`.
template <typename Impl>
double distanceQuery(const Impl& impl, const Pose& pose, double searchRadius, double stopDepth) {
    const btTransform tf = detail::movingTransform(pose, impl.center);
    double best = searchRadius;
    impl.forEachCandidate(tf, searchRadius, [&](const btConvexShape& m, const btConvexShape& f) {
        btGjkEpaSolver2::sResults result;
        if (detail::pairDistance(m, tf, f, impl.identity, result)) {
            best = std::min(best, static_cast<double>(result.distance));
            return true;
        }
        const double depth = detail::overlapDepth(m, tf, f, impl.identity);
        best = std::min(best, -depth);
        return depth <= stopDepth;
    });
    return best;
}
}  // namespace

double CollisionChecker::signedDistance(const Pose& pose, double searchRadius) const {
    return distanceQuery(*impl_, pose, searchRadius, std::numeric_limits<double>::infinity());
}

double CollisionChecker::clearance(const Pose& pose, double searchRadius) const {
    queries_.fetch_add(1, std::memory_order_relaxed);
    return distanceQuery(*impl_, pose, searchRadius, tolerance_);
}

double CollisionChecker::freeTravel(const Pose& pose, const Eigen::Vector3d& dir, double searchRadius) const {
    queries_.fetch_add(1, std::memory_order_relaxed);
    const btTransform tf = detail::movingTransform(pose, impl_->center);
    const btVector3 u = toBt(dir);
    double travel = searchRadius;
    impl_->forEachCandidate(tf, searchRadius, [&](const btConvexShape& m, const btConvexShape& f) {
        btGjkEpaSolver2::sResults result;
        if (detail::pairDistance(m, tf, f, impl_->identity, result)) {
            // result.normal points from the fixed piece to the moving one: approach rate = -u . normal.
            const double rate = -u.dot(result.normal);
            if (rate > 1e-12) travel = std::min(travel, static_cast<double>(result.distance) / rate);
            return true;
        }
        const double depth = detail::overlapDepth(m, tf, f, impl_->identity);
        if (depth > tolerance_) {
            travel = -depth;
            return false;
        }
        travel = std::min(travel, 0.0);
        return true;
    });
    return travel;
}

}  // namespace unbolt
