#include "core/CollisionChecker.h"


#include <algorithm>
#include <cmath>
#include <limits>

#include "core/BulletShapes.h"
#include "core/Errors.h"
#include "core/detail/PieceTree.h"

namespace unbolt {

using detail::makeHullShape;
using detail::toBt;

using detail::PieceTree;

/// Below this fraction of the tolerance a GJK gap's normal (witness difference / distance) is not trusted.
constexpr double kTrustedGap = 1e-6;

/// For a flat (triangle) fixed piece: true when the moving piece lies beyond one of the triangle's edges,
/// in the triangle's plane, by more than `grow` (the separating axes GJK would find for a piece beside the
/// triangle, at three support queries instead of a GJK run; with grow = -tolerance, a translation shorter
/// than the tolerance separates them).
bool outsideAnEdge(const btConvexShape& piece, const btTransform& tf, const btConvexHullShape& triangle, double grow) {
    if (triangle.getNumPoints() != 3) return false;
    const btVector3* p = triangle.getUnscaledPoints();
    const btVector3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    if (n.length2() <= 0) return false;
    for (int e = 0; e < 3; ++e) {
        const btVector3& a = p[e];
        const btVector3& b = p[(e + 1) % 3];
        const btVector3& c = p[(e + 2) % 3];
        btVector3 out = (b - a).cross(n);
        if (out.dot(c - a) > 0) out = -out;
        const double len = out.length();
        if (len <= 0) continue;
        out /= len;
        const btVector3 local = out * tf.getBasis();
        const double down = out.dot(tf(piece.localGetSupportingVertexWithoutMargin(-local)));
        if (down > out.dot(a) + grow) return true;
    }
    return false;
}

struct CollisionChecker::Impl {
    std::vector<std::unique_ptr<btConvexHullShape>> moving;  // pieces in assembled coordinates
    std::vector<std::unique_ptr<btConvexHullShape>> fixed;   // pieces in world coordinates
    std::vector<double> movingRadius;  // per moving piece: largest distance of its points from `center`
    double radius = 0.0;               // over all moving pieces
    PieceTree fixedTree;
    Eigen::Vector3d center;
    btTransform identity = btTransform::getIdentity();

    /// Visits every (moving piece, fixed piece) pair whose AABBs overlap after growing by `grow` and whose
    /// slabs do not prove them further apart than `grow` (such a pair is separated, so it could only report
    /// "no penetration" and a distance above `grow`, which no query keeps).
    /// `visit(movingShape, fixedShape, movingIndex)` returns false to stop early. Returns false if stopped.
    template <typename Visit>
    bool forEachCandidate(const btTransform& tf, double grow, Visit&& visit) const {
        return forEachCandidate(tf, grow, visit,
                                [](const PieceTree::Slab&, double, double, std::size_t) { return false; });
    }

    /// The same, and a node is also skipped when `skip(slab, down, up, movingIndex)` says so for one of its
    /// slabs or the three axis slabs of its box, given the moving piece's extent [down, up] along the slab normal.
    template <typename Visit, typename Skip>
    bool forEachCandidate(const btTransform& tf, double grow, Visit&& visit, Skip&& skip) const {
        thread_local std::vector<int> stack;
        if (fixedTree.empty()) return true;
        const btVector3 margin(grow, grow, grow);
        const btMatrix3x3& basis = tf.getBasis();
        for (std::size_t m = 0; m < moving.size(); ++m) {
            const auto& shape = moving[m];
            btVector3 lo, hi;
            shape->getAabb(tf, lo, hi);
            const btVector3 glo = lo - margin, ghi = hi + margin;
            stack.clear();
            stack.push_back(0);
            while (!stack.empty()) {
                const PieceTree::Node& node = fixedTree.node(stack.back());
                stack.pop_back();
                if (node.min.x() > ghi.x() || node.max.x() < glo.x() || node.min.y() > ghi.y() ||
                    node.max.y() < glo.y() || node.min.z() > ghi.z() || node.max.z() < glo.z())
                    continue;
                bool outside = false;
                for (int a = 0; a < 3 && !outside; ++a) {
                    btVector3 axis(0, 0, 0);
                    axis[a] = 1;
                    outside = skip(PieceTree::Slab{axis, node.min[a], node.max[a]}, lo[a], hi[a], m);
                }
                for (int k = 0; k < node.slabCount && !outside; ++k) {
                    const PieceTree::Slab& slab = node.slabs[static_cast<std::size_t>(k)];
                    double down, up;
                    if (k < node.exactSlabs) {
                        // The moving piece's extent along the slab normal (support points, in its own frame).
                        const btVector3 local = slab.normal * basis;  // = basis^T normal
                        up = slab.normal.dot(tf(shape->localGetSupportingVertexWithoutMargin(local)));
                        down = slab.normal.dot(tf(shape->localGetSupportingVertexWithoutMargin(-local)));
                    } else {
                        // A principal axis: its box's extent (no support query; wider, so still sound).
                        const btVector3& n = slab.normal;
                        const double c = n.dot(0.5 * (lo + hi));
                        const double h = 0.5 * (std::abs(n.x()) * (hi.x() - lo.x()) + std::abs(n.y()) * (hi.y() - lo.y()) +
                                                std::abs(n.z()) * (hi.z() - lo.z()));
                        down = c - h;
                        up = c + h;
                    }
                    outside = down > slab.hi + grow || up < slab.lo - grow || skip(slab, down, up, m);
                }
                if (outside) continue;
                if (node.piece >= 0) {
                    const btConvexHullShape& piece = *fixed[static_cast<std::size_t>(node.piece)];
                    if (outsideAnEdge(*shape, tf, piece, grow)) continue;
                    if (!visit(*shape, piece, m)) return false;
                    continue;
                }
                stack.push_back(node.left);
                stack.push_back(node.right);
            }
        }
        return true;
    }
};

using detail::pairDepth;

namespace {
void checkTolerance(double tolerance) {
    if (!(tolerance > 0) || !std::isfinite(tolerance))
        throw InputError("penetration tolerance", "must be a positive finite number, got " + std::to_string(tolerance),
                         "pass a value > 0 (scene units)");
}
}  // namespace

CollisionChecker::CollisionChecker(std::shared_ptr<const Scene> scene, double penetrationTolerance)
    : scene_(std::move(scene)), tolerance_(penetrationTolerance) {
    if (!scene_) throw InputError("collision checker", "no scene given");
    checkTolerance(tolerance_);
    scene_->validate();
    auto impl = std::make_shared<Impl>();
    impl->center = scene_->rotationCenter();
    for (const auto& piece : scene_->moving().pieces) {
        impl->moving.push_back(makeHullShape(piece.points));
        double r = 0.0;
        for (const auto& p : piece.points) r = std::max(r, (p - impl->center).norm());
        impl->movingRadius.push_back(r);
        impl->radius = std::max(impl->radius, r);
    }
    for (std::size_t i = 1; i < scene_->parts.size(); ++i)
        for (const auto& piece : scene_->parts[i].pieces) impl->fixed.push_back(makeHullShape(piece.points));
    impl->fixedTree.build(impl->fixed);
    impl_ = std::move(impl);
}

CollisionChecker::CollisionChecker(const CollisionChecker& structures, double penetrationTolerance)
    : scene_(structures.scene_), tolerance_(penetrationTolerance), impl_(structures.impl_) {
    checkTolerance(tolerance_);
}

CollisionChecker::~CollisionChecker() = default;

bool CollisionChecker::isValid(const Pose& pose) const {
    queries_.fetch_add(1, std::memory_order_relaxed);
    const btTransform tf = detail::movingTransform(pose, impl_->center);
    // Boxes and slabs that overlap the piece by less than the tolerance (grow = -tolerance) are skipped: a
    // translation shorter than the tolerance separates every pair in them, so none is deeper than it. Near
    // a contact this keeps the tree walk from descending to every triangle of a finely tessellated wall.
    return impl_->forEachCandidate(tf, -tolerance_, [&](const btConvexShape& m, const btConvexShape& f, std::size_t) {
        return pairDepth(m, tf, f, impl_->identity) <= tolerance_;
    });
}

double CollisionChecker::penetrationDepth(const Pose& pose) const {
    queries_.fetch_add(1, std::memory_order_relaxed);
    const btTransform tf = detail::movingTransform(pose, impl_->center);
    double deepest = 0.0;
    impl_->forEachCandidate(tf, 0.0, [&](const btConvexShape& m, const btConvexShape& f, std::size_t) {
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
    impl.forEachCandidate(tf, searchRadius, [&](const btConvexShape& m, const btConvexShape& f, std::size_t) {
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
    // A node whose slab the piece lies in front of (or behind) cannot be reached sooner than that gap over the
    // approach rate along the slab normal: every pair in it has at least that much free travel.
    auto beyondReach = [&](const PieceTree::Slab& slab, double down, double up, std::size_t) {
        const double rate = -slab.normal.dot(u);
        if (down > slab.hi) return rate <= 0 || (down - slab.hi) >= travel * rate;
        if (up < slab.lo) return rate >= 0 || (slab.lo - up) >= -travel * rate;
        return false;
    };
    impl_->forEachCandidate(tf, searchRadius, [&](const btConvexShape& m, const btConvexShape& f, std::size_t) {
        btGjkEpaSolver2::sResults result;
        if (detail::pairDistance(m, tf, f, impl_->identity, result)) {
            // GJK's normal, in the moving piece's frame, points from the fixed piece to the moving one (not
            // trusted at a gap down at the rounding: then the approach rate is taken as 1).
            const double rate = result.distance > kTrustedGap * tolerance_ ? -u.dot(tf.getBasis() * result.normal) : 1.0;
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
    }, beyondReach);
    return travel;
}

double CollisionChecker::contactTravel(const Pose& pose, const Eigen::Vector3d& velocity, double spin,
                                       double searchRadius, double depthLimit) const {
    queries_.fetch_add(1, std::memory_order_relaxed);
    const Impl& impl = *impl_;
    const btTransform tf = detail::movingTransform(pose, impl.center);
    const btVector3 v = toBt(velocity);
    const double speed = velocity.norm() + spin * impl.radius;  // no point of the moving part moves faster
    if (!(speed > 0)) return isValid(pose) ? std::numeric_limits<double>::infinity() : -penetrationDepth(pose);
    const double negligible = 1e-12 * speed;
    // Pairs not examined are more than searchRadius apart: none gets deeper than depthLimit sooner than this.
    double travel = (searchRadius + depthLimit) / speed;
    // Over a parameter step s a point of moving piece m moves by s v plus at most s spin r_m (the slerp turns
    // at a constant rate), so the piece's gap to anything along a unit n closes at most at -n.v + spin r_m.
    auto closing = [&](const btVector3& n, std::size_t m) { return -n.dot(v) + spin * impl.movingRadius[m]; };
    // A slab the piece lies at most depthLimit into, on either side: every pair in it is less deep than the
    // piece's overlap with the slab (pushing the piece out of the slab separates them all), and that overlap
    // grows no faster than the closing rate.
    auto beyondReach = [&](const PieceTree::Slab& slab, double down, double up, std::size_t m) {
        for (int side = 0; side < 2; ++side) {
            const double gap = side == 0 ? down - slab.hi : slab.lo - up;
            if (gap < -depthLimit) continue;
            const double rate = closing(side == 0 ? slab.normal : -slab.normal, m);
            if (rate <= negligible || gap + depthLimit >= travel * rate) return true;
        }
        return false;
    };
    impl.forEachCandidate(tf, searchRadius, [&](const btConvexShape& ms, const btConvexShape& f, std::size_t m) {
        // The signed distance sd of two convex sets is convex along a translation, so it stays above its
        // tangent: sd(s) >= sd(0) - s rate with rate = -n.v (n the unit normal from the fixed piece to the moving
        // one: GJK's when apart, EPA's when overlapping), less s spin r_m for the turn. The pair's depth stays
        // within depthLimit until (sd + depthLimit) / rate.
        btGjkEpaSolver2::sResults result;
        double sd = 0.0, rate = velocity.norm() + spin * impl.movingRadius[m];  // EPA failed (touching): any way
        if (detail::pairDistance(ms, tf, f, impl.identity, result)) {
            sd = result.distance;
            // GJK's normal is the witnesses' difference over their distance: trusted only while that is not
            // down at the rounding of the coordinates (then the pair closes at most at the top speed).
            if (sd > kTrustedGap * tolerance_) rate = closing(tf.getBasis() * result.normal, m);
        } else if (btGjkEpaSolver2::Penetration(&ms, tf, &f, impl.identity, detail::gjkGuess(tf, impl.identity), result,
                                                false)) {
            sd = std::min(0.0, static_cast<double>(result.distance));
            if (-sd > tolerance_) {
                travel = sd;
                return false;
            }
            rate = closing(tf.getBasis() * result.normal, m);
        }
        if (rate > negligible) travel = std::min(travel, std::max(0.0, (sd + depthLimit) / rate));
        return true;
    }, beyondReach);
    return travel;
}

}  // namespace unbolt
