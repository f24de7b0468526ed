#include "core/CollisionChecker.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/BulletShapes.h"
#include "core/Errors.h"
#include "core/detail/CandidateWalk.h"
#include "core/detail/PairMemo.h"
#include "core/detail/PieceAxes.h"
#include "core/detail/PieceTree.h"
#include "core/detail/VertexTravel.h"

namespace unbolt {

using detail::makeHullShape;
using detail::toBt;

using detail::PieceAxes;
using detail::PieceTree;
using detail::pieceAxes;
using detail::vertexDeeper;

/// Below this fraction of the tolerance a GJK gap's normal (witness difference / distance) is not trusted.
constexpr double kTrustedGap = 1e-6;
constexpr double kAxisRadiusShare = 0.9;  // a turn's axis bounds are used when the part is this much tighter about it

struct CollisionChecker::Impl {
    std::vector<std::unique_ptr<btConvexHullShape>> moving;  // pieces in assembled coordinates
    std::vector<std::unique_ptr<btConvexHullShape>> fixed;   // pieces in world coordinates
    std::vector<PieceAxes> movingAxes, fixedAxes;  // each piece's face normals (pieceAxes)
    std::vector<btVector3> movingNormal, fixedNormal;  // a flat piece's unit normal (its own frame), else zero
    std::vector<double> movingRadius;  // per moving piece: largest distance of its points from `center`
    std::vector<double> movingNodeRadius;  // per movingTree node: the largest of its pieces'
    double radius = 0.0;               // over all moving pieces
    PieceTree fixedTree;               // over the fixed pieces, in world coordinates
    PieceTree movingTree;              // over the moving pieces, in the moving part's (assembled) frame
    Eigen::Vector3d center;
    btTransform identity = btTransform::getIdentity();
    std::uint64_t id = nextId();  // the PairMemo's name for these structures (never reused)

    static std::uint64_t nextId() {
        static std::atomic<std::uint64_t> last{0};
        return ++last;
    }

    /// Visits every (moving piece, fixed piece) pair whose AABBs overlap after growing by `grow` and whose
    /// slabs do not prove them further apart than `grow` (such a pair is separated, so it could only report
    /// "no penetration" and a distance above `grow`, which no query keeps).
    /// `visit(movingShape, fixedShape, movingIndex, fixedIndex)` returns false to stop early. Returns false if stopped.
    template <typename Visit>
    bool forEachCandidate(const btTransform& tf, double grow, Visit&& visit) const {
        return forEachCandidate(tf, grow, visit, [](const PieceTree::Slab&, double, double, double) { return false; });
    }

    /// The part's largest distance from the line through `center` along the unit `axis` (its root box's corners),
    /// at most `radius`.
    double partAxisRadius(const btVector3& axis) const {
        if (movingTree.empty()) return radius;
        return std::min(radius, boxAxisRadius(movingTree.node(0).min, movingTree.node(0).max, axis));
    }

    /// Moving piece m's distance from that line along `spinAxis` (its points': a hull's farthest is a vertex), at
    /// most from the centre; from the centre when `spinAxis` is null.
    double pieceRadius(const btConvexShape& shape, std::size_t m, const btVector3* spinAxis) const {
        if (!spinAxis) return movingRadius[m];
        const auto& hull = static_cast<const btConvexHullShape&>(shape);
        return std::min(movingRadius[m], axisRadius(hull.getUnscaledPoints(), hull.getNumPoints(), *spinAxis));
    }

    /// contactTravel's bound for a pair with a flat (surface) piece: vertexTravel along the pair's normal (world; null
    /// when none) and the flat pieces' planes. -1 for a pair of solid pieces (they keep the per-pair rate alone).
    double surfaceTravel(const btConvexShape& ms, const btTransform& tf, const btConvexShape& f, std::size_t m,
                         std::size_t fi, const btVector3* pairNormal, const detail::WorldMotion& world,
                         double depthLimit) const {
        const btVector3& mn = movingNormal[m];
        const btVector3& fn = fixedNormal[fi];
        if (mn.isZero() && fn.isZero()) return -1.0;
        btVector3 axes[3];
        int count = 0;
        if (pairNormal) axes[count++] = *pairNormal;
        if (!fn.isZero()) axes[count++] = fn;
        if (!mn.isZero()) axes[count++] = tf.getBasis() * mn;
        return detail::vertexTravel(static_cast<const btConvexHullShape&>(ms), tf,
                                    static_cast<const btConvexHullShape&>(f), world, axes, count, depthLimit);
    }

    /// Largest distance of `points` (the moving part's frame) from the line through `center` along the unit `axis`.
    double axisRadius(const btVector3* points, int count, const btVector3& axis) const {
        double r2 = 0.0;
        for (int i = 0; i < count; ++i) {
            const btVector3 d = points[i] - toBt(center);
            r2 = std::max(r2, d.length2() - d.dot(axis) * d.dot(axis));
        }
        return std::sqrt(std::max(0.0, r2));
    }

    /// The same for a box's points: at a corner (the distance to a line is convex).
    double boxAxisRadius(const btVector3& lo, const btVector3& hi, const btVector3& axis) const {
        btVector3 corners[8];
        for (int i = 0; i < 8; ++i)
            corners[i] = btVector3((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
        return axisRadius(corners, 8, axis);
    }

    /// The same, and a node pair is also skipped when `skip(slab, down, up, radius)` says so for a slab that bounds
    /// every point of the fixed node, given the moving node's extent [down, up] along the slab normal and the
    /// largest distance `radius` of a moving node's point from the rotation centre. The walk descends both trees
    /// (node pairs, the larger node split first, detail::CandidateWalk); a pair is skipped when one of these proves
    /// it further apart than `grow`: the boxes, the fixed node's slabs against the moving node's oriented box (at a
    /// moving leaf its support points along the mean-normal slab), the moving node's box axes and slabs against the
    /// fixed node's box, and at two leaves the triangle's edges and both pieces' face normals.
    /// `spinAxis` (a unit vector in the moving part's frame, or null): the radius passed to `skip` is then the
    /// node's largest distance from the line through the rotation centre along it (a turn about that line moves
    /// no point faster than spin x that), at most the distance from the centre.
    template <typename Visit, typename Skip>
    bool forEachCandidate(const btTransform& tf, double grow, Visit&& visit, Skip&& skip,
                          const btVector3* spinAxis = nullptr) const {
        if (fixedTree.empty() || movingTree.empty()) return true;
        detail::CandidateWalk<Impl, std::remove_reference_t<Skip>> walk(*this, tf, grow, skip, spinAxis);
        return walk.run(visit);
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
        impl->movingAxes.push_back(pieceAxes(piece));
        impl->movingNormal.push_back(detail::flatNormal(*impl->moving.back()));
        double r = 0.0;
        for (const auto& p : piece.points) r = std::max(r, (p - impl->center).norm());
        impl->movingRadius.push_back(r);
        impl->radius = std::max(impl->radius, r);
    }
    for (std::size_t i = 1; i < scene_->parts.size(); ++i)
        for (const auto& piece : scene_->parts[i].pieces) {
            impl->fixed.push_back(makeHullShape(piece.points));
            impl->fixedAxes.push_back(pieceAxes(piece));
            impl->fixedNormal.push_back(detail::flatNormal(*impl->fixed.back()));
        }
    impl->fixedTree.build(impl->fixed);
    impl->movingTree.build(impl->moving);
    impl->movingNodeRadius.assign(static_cast<std::size_t>(impl->movingTree.size()), 0.0);
    for (int i = impl->movingTree.size() - 1; i >= 0; --i) {  // children come after their parent
        const PieceTree::Node& n = impl->movingTree.node(i);
        impl->movingNodeRadius[static_cast<std::size_t>(i)] =
            n.piece >= 0 ? impl->movingRadius[static_cast<std::size_t>(n.piece)]
                         : std::max(impl->movingNodeRadius[static_cast<std::size_t>(n.left)],
                                    impl->movingNodeRadius[static_cast<std::size_t>(n.right)]);
    }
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
    const Impl& impl = *impl_;
    return impl.forEachCandidate(tf, -tolerance_, [&](const btConvexShape& m, const btConvexShape& f, std::size_t mi,
                                                      std::size_t fi) {
        btGjkEpaSolver2::sResults result;
        if (detail::pairDistance(m, tf, f, impl.identity, result)) return true;
        // Overlapping: a vertex deeper than the tolerance inside the other piece proves the pair deeper (no EPA).
        if (vertexDeeper(static_cast<const btConvexHullShape&>(m), tf, impl.fixedAxes[fi], tolerance_) ||
            vertexDeeper(static_cast<const btConvexHullShape&>(f), tf.inverse(), impl.movingAxes[mi], tolerance_))
            return false;
        // The separating axis theorem on the pieces' faces and edges, before EPA.
        const detail::AxisDepth byAxes =
            detail::axisDepth(static_cast<const btConvexHullShape&>(m), tf, impl.movingAxes[mi],
                              static_cast<const btConvexHullShape&>(f), impl.fixedAxes[fi], tolerance_);
        if (byAxes != detail::AxisDepth::Unknown) return byAxes == detail::AxisDepth::Shallow;
        return detail::overlapDepth(m, tf, f, impl.identity) <= tolerance_;
    });
}

double CollisionChecker::penetrationDepth(const Pose& pose) const {
    queries_.fetch_add(1, std::memory_order_relaxed);
    const btTransform tf = detail::movingTransform(pose, impl_->center);
    double deepest = 0.0;
    impl_->forEachCandidate(tf, 0.0, [&](const btConvexShape& m, const btConvexShape& f, std::size_t, std::size_t) {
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
    impl.forEachCandidate(tf, searchRadius, [&](const btConvexShape& m, const btConvexShape& f, std::size_t, std::size_t) {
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

/// contactTravel's verdict on a pair GJK found overlapping, by the separating axis theorem (forEachSatAxis)
/// instead of EPA. On the whole set of axes the least overlap is the depth, along its axis: deeper than the
/// tolerance by more than the slack, `travel` is minus the depth; no deeper than the tolerance, `travel` is the
/// longest any axis proves the pair stays within depthLimit (its gap closes at most at closing(n, r)), at least
/// what the depth's own axis (EPA's) gives. `known` is false otherwise: EPA decides.
struct SatTravel {
    bool known = false;
    double travel = 0.0;
};
template <typename Impl, typename Closing>
SatTravel satTravel(const Impl& impl, const btConvexShape& ms, const btTransform& tf, const btConvexShape& fs,
                    std::size_t m, std::size_t f, double tolerance, double depthLimit, double negligible,
                    const Closing& closing, double r) {
    double least = std::numeric_limits<double>::infinity(), best = -1.0;
    const bool whole = detail::forEachSatAxis(
        static_cast<const btConvexHullShape&>(ms), tf, impl.movingAxes[m], static_cast<const btConvexHullShape&>(fs),
        impl.fixedAxes[f], [&](const btVector3& n, double gap) {
            least = std::min(least, -gap);
            if (gap + depthLimit >= 0) {
                const double rate = closing(n, r);
                best = std::max(
                    best, rate > negligible ? (gap + depthLimit) / rate : std::numeric_limits<double>::infinity());
            }
            return true;
        });
    if (!whole) return {};
    if (least > tolerance + impl.movingAxes[m].slack + impl.fixedAxes[f].slack) return {true, -least};
    if (least <= tolerance && best >= 0.0) return {true, best};
    return {};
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
    auto beyondReach = [&](const PieceTree::Slab& slab, double down, double up, double) {
        const double rate = -slab.normal.dot(u);
        if (down > slab.hi) return rate <= 0 || (down - slab.hi) >= travel * rate;
        if (up < slab.lo) return rate >= 0 || (slab.lo - up) >= -travel * rate;
        return false;
    };
    impl_->forEachCandidate(tf, searchRadius, [&](const btConvexShape& m, const btConvexShape& f, std::size_t, std::size_t) {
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
    return contactTravel(pose, velocity, spin, nullptr, searchRadius, depthLimit);
}

double CollisionChecker::contactTravel(const Pose& pose, const Eigen::Vector3d& velocity,
                                       const Eigen::Vector3d& angularVelocity, double searchRadius,
                                       double depthLimit) const {
    const double spin = angularVelocity.norm();
    if (!(spin > 0)) return contactTravel(pose, velocity, 0.0, nullptr, searchRadius, depthLimit);
    // The turn's axis in the part's frame: a slerp turns about a fixed world axis, which the part carries along.
    const Eigen::Vector3d axis = pose.rotation.conjugate() * (angularVelocity / spin);
    return contactTravel(pose, velocity, spin, &axis, searchRadius, depthLimit);
}

double CollisionChecker::contactTravel(const Pose& pose, const Eigen::Vector3d& velocity, double spin,
                                       const Eigen::Vector3d* bodyAxis, double searchRadius, double depthLimit) const {
    queries_.fetch_add(1, std::memory_order_relaxed);
    const Impl& impl = *impl_;
    const btTransform tf = detail::movingTransform(pose, impl.center);
    const btVector3 v = toBt(velocity);
    const btVector3 axis = bodyAxis ? toBt(*bodyAxis) : btVector3(0, 0, 0);
    // The axis bounds are used only when they bound the whole part tighter than its distance from the centre
    // (its box's corners about the axis): else the pairs' bounds would outrun the tree nodes' (a nut about its
    // own axis: 11% longer steps for 4x the pairs visited per query).
    const double partRadius = bodyAxis && spin > 0 ? impl.partAxisRadius(axis) : impl.radius;
    const btVector3* spinAxis = partRadius < kAxisRadiusShare * impl.radius ? &axis : nullptr;
    const double speed = velocity.norm() + spin * partRadius;  // no point of the moving part moves faster
    if (!(speed > 0)) return isValid(pose) ? std::numeric_limits<double>::infinity() : -penetrationDepth(pose);
    const double negligible = 1e-12 * speed;
    // Pairs not examined are more than searchRadius apart: none gets deeper than depthLimit sooner than this.
    double travel = (searchRadius + depthLimit) / speed;
    // Over a parameter step s a point p of moving piece m moves at v + w x (p - c) (the slerp turns at a constant
    // rate w about a fixed world axis), so the piece's gap to anything along a fixed unit n (the width of the slab
    // between them, which the signed distance never falls below, equal to it along GJK's or EPA's normal) closes
    // at most at -n.v + spin |n x w^| r_m: (w x (p - c)) . n is (p - c) . (n x w), and n x w is normal to w, so
    // only p's distance from the turn's axis counts (r_m bounds it). A wall whose normal is along the axis
    // bounds the turn only by the translation: a part turning between parallel walls (a bayonet's lug under its
    // groove's ceiling, a bracket's leg in a slot).
    const btVector3 worldAxis = bodyAxis ? tf.getBasis() * axis : btVector3(0, 0, 0);
    auto closing = [&](const btVector3& n, double r) {
        const double across = bodyAxis ? std::min(1.0, static_cast<double>(n.cross(worldAxis).length())) : 1.0;
        return -n.dot(v) + spin * r * across;
    };
    // A slab the piece lies at most depthLimit into, on either side: every pair in it is less deep than the
    // piece's overlap with the slab (pushing the piece out of the slab separates them all), and that overlap
    // grows no faster than the closing rate.
    auto beyondReach = [&](const PieceTree::Slab& slab, double down, double up, double r) {
        for (int side = 0; side < 2; ++side) {
            const double gap = side == 0 ? down - slab.hi : slab.lo - up;
            if (gap < -depthLimit) continue;
            const double rate = closing(side == 0 ? slab.normal : -slab.normal, r);
            if (rate <= negligible || gap + depthLimit >= travel * rate) return true;
        }
        return false;
    };
    // A pair with a flat (surface) piece: also the bound from each moving vertex's own motion (Impl::surfaceTravel),
    // which needs the turn's axis.
    const detail::WorldMotion world{v, worldAxis, toBt(impl.center + pose.translation), spin};
    const bool vertexBound = spin == 0.0 || bodyAxis;
    auto surfaceTravel = [&](const btConvexShape& ms, const btConvexShape& f, std::size_t m, std::size_t fi,
                             const btVector3* pairNormal) {
        return vertexBound ? impl.surfaceTravel(ms, tf, f, m, fi, pairNormal, world, depthLimit) : -1.0;
    };
    impl.forEachCandidate(
        tf, searchRadius,
        [&](const btConvexShape& ms, const btConvexShape& f, std::size_t m, std::size_t fi) {
            // The signed distance sd of two convex sets is convex along a translation, so it stays above its
            // tangent: sd(s) >= sd(0) - s rate with rate = -n.v (n the unit normal from the fixed piece to the moving
            // one: GJK's when apart, EPA's when overlapping), less s spin r_m for the turn. The pair's depth stays
            // within depthLimit until (sd + depthLimit) / rate.
            btGjkEpaSolver2::sResults result;
            const double rm = impl.pieceRadius(ms, m, spinAxis);
            double sd = 0.0, rate = velocity.norm() + spin * rm;  // EPA failed (touching): any way
            bool normal = false;  // result.normal holds the pair's (GJK's or EPA's)
            thread_local detail::PairMemo memo;  // test motions from one contact state all start there
            if (memo.distance(impl.id, tf, m, fi, result, [&](btGjkEpaSolver2::sResults& r) {
                    return detail::pairDistance(ms, tf, f, impl.identity, r);
                })) {
                sd = result.distance;
                normal = true;
                // GJK's normal is the witnesses' difference over their distance: trusted only while that is not
                // down at the rounding of the coordinates (then the pair closes at most at the top speed).
                if (sd > kTrustedGap * tolerance_) rate = closing(tf.getBasis() * result.normal, rm);
            } else if (const SatTravel sat =
                           satTravel(impl, ms, tf, f, m, fi, tolerance_, depthLimit, negligible, closing, rm);
                       sat.known) {  // a resting contact, or a deep one, between two small polyhedra: no EPA
                if (sat.travel < 0.0) {
                    travel = sat.travel;
                    return false;
                }
                travel = std::min(travel, std::max(sat.travel, surfaceTravel(ms, f, m, fi, nullptr)));
                return true;
            } else if (btGjkEpaSolver2::Penetration(&ms, tf, &f, impl.identity, detail::gjkGuess(tf, impl.identity),
                                                    result, false)) {
                sd = std::min(0.0, static_cast<double>(result.distance));
                if (-sd > tolerance_) {
                    travel = sd;
                    return false;
                }
                normal = true;
                rate = closing(tf.getBasis() * result.normal, rm);
            }
            double bound = rate > negligible ? std::max(0.0, (sd + depthLimit) / rate) : std::numeric_limits<double>::infinity();
            if (bound < travel) {
                const btVector3 n = tf.getBasis() * result.normal;
                bound = std::max(bound, surfaceTravel(ms, f, m, fi, normal ? &n : nullptr));
            }
            travel = std::min(travel, bound);
            return true;
        },
        beyondReach, spinAxis);
    return travel;
}

}  // namespace unbolt
