#include "core/CollisionChecker.h"

#include <BulletCollision/BroadphaseCollision/btDbvt.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>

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

    /// Visits every (moving piece, fixed piece) pair whose AABBs overlap after growing by `grow`, except
    /// pairs GJK proves further apart than `grow` on the way down (see below): such a pair is separated, so
    /// it could only have reported "no penetration" and a distance above `grow`, which no query keeps.
    /// `visit(movingShape, fixedShape)` returns false to stop early. Returns false if stopped.
    template <typename Visit>
    bool forEachCandidate(const btTransform& tf, double grow, Visit&& visit) const {
        thread_local std::vector<const btDbvtNode*> stack;
        const btVector3 margin(grow, grow, grow);
        for (const auto& shape : moving) {
            btVector3 lo, hi;
            shape->getAabb(tf, lo, hi);
            const btDbvtVolume query = btDbvtVolume::FromMM(lo - margin, hi + margin);
            stack.clear();
            if (fixedTree.m_root) stack.push_back(fixedTree.m_root);
            while (!stack.empty()) {
                const btDbvtNode* node = stack.back();
                stack.pop_back();
                if (!Intersect(node->volume, query)) continue;
                if (node->isleaf()) {
                    if (!visit(*shape, *fixed[static_cast<std::size_t>(reinterpret_cast<std::intptr_t>(node->data))]))
                        return false;
                    continue;
                }
                // A convex piece inside a curved wall overlaps the boxes of thousands of the wall's triangles
                // (a rod in a finely tessellated bore). A box of the tree whose GJK distance to the piece
                // exceeds `grow` holds no pair that matters: this keeps the query time near constant as the
                // triangle count grows, where the box test alone grows with it.
                if (separatedFrom(*shape, tf, node->volume, grow)) continue;
                stack.push_back(node->childs[0]);
                stack.push_back(node->childs[1]);
            }
        }
        return true;
    }

    /// True when GJK finds the piece at `tf` further than `grow` from the box.
    static bool separatedFrom(const btConvexShape& piece, const btTransform& tf, const btDbvtVolume& box, double grow) {
        btBoxShape shape(box.Extents());
        shape.setMargin(0.0);
        btTransform at = btTransform::getIdentity();
        at.setOrigin(box.Center());
        btGjkEpaSolver2::sResults result;
        return detail::pairDistance(piece, tf, shape, at, result) && result.distance > grow;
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
