#include "core/CollisionChecker.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "core/BulletShapes.h"
#include "core/Errors.h"
#include "core/detail/PairMemo.h"
#include "core/detail/PieceAxes.h"
#include "core/detail/PieceTree.h"

namespace unbolt {

using detail::makeHullShape;
using detail::toBt;

using detail::PieceAxes;
using detail::PieceAxis;
using detail::PieceTree;
using detail::hullExtent;
using detail::outsideAnEdge;
using detail::pieceAxes;
using detail::vertexDeeper;
using detail::kNodePieceAxes;

/// Below this fraction of the tolerance a GJK gap's normal (witness difference / distance) is not trusted.
constexpr double kTrustedGap = 1e-6;
constexpr double kAxisRadiusShare = 0.9;  // a turn's axis bounds are used when the part is this much tighter about it

struct CollisionChecker::Impl {
    std::vector<std::unique_ptr<btConvexHullShape>> moving;  // pieces in assembled coordinates
    std::vector<std::unique_ptr<btConvexHullShape>> fixed;   // pieces in world coordinates
    std::vector<PieceAxes> movingAxes, fixedAxes;  // each piece's face normals (pieceAxes)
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

    /// The moving tree node's box placed at the query's pose: an oriented box (world centre, local half sizes)
    /// and its world AABB.
    struct Placed {
        btVector3 center, half, lo, hi;
        double radius;  // largest distance of the node's points from the centre (or the spin axis)
    };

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
    /// (node pairs, the larger node split first); a pair is skipped when one of these proves it further apart
    /// than `grow`: the boxes, the fixed node's slabs against the moving node's oriented box (at a moving leaf
    /// its support points along the mean-normal slab), the moving node's box axes and slabs against the fixed
    /// node's box, and at two leaves the triangle's edges and both pieces' face normals.
    /// `spinAxis` (a unit vector in the moving part's frame, or null): the radius passed to `skip` is then the
    /// node's largest distance from the line through the rotation centre along it (a turn about that line moves
    /// no point faster than spin x that), at most the distance from the centre.
    template <typename Visit, typename Skip>
    bool forEachCandidate(const btTransform& tf, double grow, Visit&& visit, Skip&& skip,
                          const btVector3* spinAxis = nullptr) const {
        if (fixedTree.empty() || movingTree.empty()) return true;
        thread_local std::vector<std::pair<int, int>> stack;
        thread_local std::vector<Placed> placed;
        thread_local std::vector<std::uint64_t> stamp;
        thread_local std::uint64_t round = 0;
        ++round;
        if (static_cast<int>(placed.size()) < movingTree.size()) {
            placed.resize(static_cast<std::size_t>(movingTree.size()));
            stamp.resize(placed.size(), 0);
        }
        const btMatrix3x3& basis = tf.getBasis();
        const btVector3& origin = tf.getOrigin();
        auto place = [&](int mi) -> const Placed& {
            Placed& p = placed[static_cast<std::size_t>(mi)];
            if (stamp[static_cast<std::size_t>(mi)] == round) return p;
            stamp[static_cast<std::size_t>(mi)] = round;
            const PieceTree::Node& m = movingTree.node(mi);
            p.center = tf(0.5 * (m.min + m.max));
            p.half = 0.5 * (m.max - m.min);
            const btVector3 ext(basis[0].absolute().dot(p.half), basis[1].absolute().dot(p.half),
                                basis[2].absolute().dot(p.half));
            p.lo = p.center - ext;
            p.hi = p.center + ext;
            p.radius = movingNodeRadius[static_cast<std::size_t>(mi)];
            if (spinAxis) p.radius = std::min(p.radius, boxAxisRadius(m.min, m.max, *spinAxis));
            return p;
        };
        // A node's extent along a direction n: the projection of its box, narrowed by its mean-normal slab (s, [lo, hi])
        // when it has one: with n = a s + w, n.x = a (s.x) + w.x, the first term within a [lo, hi], the second
        // within the box's projection on w (two patches of a curved wall facing each other: both thin that way).
        auto narrow = [](const btVector3& n, const btVector3& s, double slo, double shi, const btVector3& c,
                         const btVector3& half, const btMatrix3x3* rot, double& lo, double& hi) {
            const double a = n.dot(s);
            const btVector3 w = n - a * s;
            const btVector3 wl = rot ? w * *rot : w;  // w in the box's frame
            const double r = std::abs(wl.x()) * half.x() + std::abs(wl.y()) * half.y() + std::abs(wl.z()) * half.z();
            const double wc = w.dot(c);
            lo = std::max(lo, wc - r + std::min(a * slo, a * shi));
            hi = std::min(hi, wc + r + std::max(a * slo, a * shi));
        };
        // The placed moving node (its oriented box and mean-normal slab) on a world direction.
        auto movingExtent = [&](const PieceTree::Node& m, const Placed& p, const btVector3& n, bool narrowed, double& down,
                                double& up) {
            const btVector3 local = n * basis;  // = basis^T n
            const double c = n.dot(p.center);
            const double h = std::abs(local.x()) * p.half.x() + std::abs(local.y()) * p.half.y() +
                             std::abs(local.z()) * p.half.z();
            down = c - h;
            up = c + h;
            if (narrowed && m.exactSlabs > 0) {
                const PieceTree::Slab& s = m.slabs[0];
                const btVector3 sw = basis * s.normal;
                const double offset = sw.dot(origin);
                narrow(n, sw, s.lo + offset, s.hi + offset, p.center, p.half, &basis, down, up);
            }
        };
        // The fixed node (its box and mean-normal slab) on a world direction.
        auto fixedExtent = [&](const PieceTree::Node& f, const btVector3& n, bool narrowed, double& lo, double& hi) {
            const btVector3 c = 0.5 * (f.min + f.max), h = 0.5 * (f.max - f.min);
            const double r = std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() + std::abs(n.z()) * h.z();
            lo = n.dot(c) - r;
            hi = n.dot(c) + r;
            if (narrowed && f.exactSlabs > 0) narrow(n, f.slabs[0].normal, f.slabs[0].lo, f.slabs[0].hi, c, h, nullptr, lo, hi);
        };
        auto apart = [&](const PieceTree::Slab& slab, double down, double up, double r) {
            return down > slab.hi + grow || up < slab.lo - grow || skip(slab, down, up, r);
        };
        // True when the node pair can be skipped.
        auto prune = [&](const PieceTree::Node& f, int mi) {
            const PieceTree::Node& m = movingTree.node(mi);
            const Placed& p = place(mi);
            const double r = p.radius;
            if (f.min.x() > p.hi.x() + grow || f.max.x() < p.lo.x() - grow || f.min.y() > p.hi.y() + grow ||
                f.max.y() < p.lo.y() - grow || f.min.z() > p.hi.z() + grow || f.max.z() < p.lo.z() - grow)
                return true;
            const btConvexHullShape* shape = m.piece >= 0 ? moving[static_cast<std::size_t>(m.piece)].get() : nullptr;
            // The fixed node's slabs (the mean normal's first) against the moving node.
            auto fixedSlab = [&](int k) {
                const PieceTree::Slab& slab = f.slabs[static_cast<std::size_t>(k)];
                double down, up;
                if (shape && k < f.exactSlabs) {
                    // The moving piece's extent along the slab normal (support points, in its own frame).
                    const btVector3 local = slab.normal * basis;
                    up = slab.normal.dot(tf(shape->localGetSupportingVertexWithoutMargin(local)));
                    down = slab.normal.dot(tf(shape->localGetSupportingVertexWithoutMargin(-local)));
                } else {
                    movingExtent(m, p, slab.normal, k < f.exactSlabs, down, up);  // its oriented box's (wider, so still sound)
                }
                return apart(slab, down, up, r);
            };
            // The moving node's own bounds (its box's axes and its slabs, placed) against the fixed node.
            auto movingBound = [&](const btVector3& localNormal, double lo, double hi, bool narrowed) {
                const btVector3 n = basis * localNormal;
                const double offset = n.dot(origin);
                PieceTree::Slab slab{n, 0, 0};
                fixedExtent(f, n, narrowed, slab.lo, slab.hi);
                return apart(slab, lo + offset, hi + offset, r);
            };
            for (int k = 0; k < f.exactSlabs; ++k)
                if (fixedSlab(k)) return true;
            for (int k = 0; k < m.exactSlabs; ++k)
                if (movingBound(m.slabs[static_cast<std::size_t>(k)].normal, m.slabs[static_cast<std::size_t>(k)].lo,
                                m.slabs[static_cast<std::size_t>(k)].hi, true))
                    return true;
            for (int a = 0; a < 3; ++a) {
                btVector3 axis(0, 0, 0);
                axis[a] = 1;
                if (skip(PieceTree::Slab{axis, f.min[a], f.max[a]}, p.lo[a], p.hi[a], r)) return true;
            }
            for (int k = f.exactSlabs; k < f.slabCount; ++k)
                if (fixedSlab(k)) return true;
            // A fixed piece against an inner moving node: also the piece's face normals (a triangle's plane and
            // in-plane edge normals), its exact extents against the moving node's (narrowed) oriented box.
            if (f.piece >= 0 && !shape)
                for (const PieceAxis& a : fixedAxes[static_cast<std::size_t>(f.piece)].axes) {
                    double down, up;
                    movingExtent(m, p, a.n, true, down, up);
                    if (apart(PieceTree::Slab{a.n, a.lo, a.hi}, down, up, r)) return true;
                }
            // A moving piece against an inner fixed node: the fixed node's bounds only (its own box axes and face
            // normals there cost more than the nodes they cut: gear 1k 3.9 -> 5.4 us); they are tested at the leaves.
            if (shape && f.piece < 0) return false;
            for (int a = 0; a < 3; ++a) {
                btVector3 axis(0, 0, 0);
                axis[a] = 1;
                if (movingBound(axis, m.min[a], m.max[a], false)) return true;
            }
            for (int k = m.exactSlabs; k < m.slabCount; ++k) {
                const PieceTree::Slab& slab = m.slabs[static_cast<std::size_t>(k)];
                if (movingBound(slab.normal, slab.lo, slab.hi, false)) return true;
            }
            if (shape) {
                const auto& axes = movingAxes[static_cast<std::size_t>(m.piece)].axes;
                if (axes.size() <= kNodePieceAxes)
                    for (const PieceAxis& a : axes)
                        if (movingBound(a.n, a.lo, a.hi, false)) return true;
            }
            return false;
        };
        // Two leaves: the triangle's edges, then both pieces' face normals (exact extents of both).
        auto pruneLeaves = [&](int fp, int mp, double r) {
            const btConvexHullShape& fs = *fixed[static_cast<std::size_t>(fp)];
            const btConvexHullShape& ms = *moving[static_cast<std::size_t>(mp)];
            if (outsideAnEdge(ms, tf, fs, grow)) return true;
            for (const PieceAxis& a : movingAxes[static_cast<std::size_t>(mp)].axes) {
                PieceTree::Slab slab{basis * a.n, 0, 0};
                hullExtent(fs, slab.normal, slab.lo, slab.hi);
                const double offset = slab.normal.dot(origin);
                if (apart(slab, a.lo + offset, a.hi + offset, r)) return true;
            }
            if (fs.getNumPoints() > 3)  // a flat fixed piece's axes were tested: its plane and outsideAnEdge
                for (const PieceAxis& a : fixedAxes[static_cast<std::size_t>(fp)].axes) {
                    double down, up;
                    hullExtent(ms, a.n * basis, down, up);
                    const double offset = a.n.dot(origin);
                    if (apart(PieceTree::Slab{a.n, a.lo, a.hi}, down + offset, up + offset, r)) return true;
                }
            return false;
        };
        auto sizeOf = [](const PieceTree::Node& n) { return (n.max - n.min).length2(); };
        stack.clear();
        stack.emplace_back(0, 0);
        while (!stack.empty()) {
            const auto [fi, mi] = stack.back();
            stack.pop_back();
            const PieceTree::Node& f = fixedTree.node(fi);
            const PieceTree::Node& m = movingTree.node(mi);
            if (prune(f, mi)) continue;
            if (f.piece >= 0 && m.piece >= 0) {
                if (pruneLeaves(f.piece, m.piece, place(mi).radius)) continue;
                if (!visit(*moving[static_cast<std::size_t>(m.piece)], *fixed[static_cast<std::size_t>(f.piece)],
                           static_cast<std::size_t>(m.piece), static_cast<std::size_t>(f.piece)))
                    return false;
                continue;
            }
            // Two inner nodes of about one size (diagonals within 2x) are split at once, else the larger one.
            if (f.piece < 0 && m.piece < 0 && sizeOf(f) < 4 * sizeOf(m) && sizeOf(m) < 4 * sizeOf(f)) {
                stack.emplace_back(f.left, m.left);
                stack.emplace_back(f.left, m.right);
                stack.emplace_back(f.right, m.left);
                stack.emplace_back(f.right, m.right);
            } else if (m.piece >= 0 || (f.piece < 0 && sizeOf(f) >= sizeOf(m))) {
                stack.emplace_back(f.left, mi);
                stack.emplace_back(f.right, mi);
            } else {
                stack.emplace_back(fi, m.left);
                stack.emplace_back(fi, m.right);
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
        impl->movingAxes.push_back(pieceAxes(piece));
        double r = 0.0;
        for (const auto& p : piece.points) r = std::max(r, (p - impl->center).norm());
        impl->movingRadius.push_back(r);
        impl->radius = std::max(impl->radius, r);
    }
    for (std::size_t i = 1; i < scene_->parts.size(); ++i)
        for (const auto& piece : scene_->parts[i].pieces) {
            impl->fixed.push_back(makeHullShape(piece.points));
            impl->fixedAxes.push_back(pieceAxes(piece));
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
    const double partRadius =
        bodyAxis && spin > 0 && !impl.movingTree.empty()
            ? std::min(impl.radius, impl.boxAxisRadius(impl.movingTree.node(0).min, impl.movingTree.node(0).max, axis))
            : impl.radius;
    const btVector3* spinAxis = partRadius < kAxisRadiusShare * impl.radius ? &axis : nullptr;
    // A piece's distance from the turn's axis (its points': a hull's farthest is a vertex), at most from the centre.
    const auto pieceRadius = [&](const btConvexShape& shape, std::size_t m) {
        double r = impl.movingRadius[m];
        if (!spinAxis) return r;
        const auto& hull = static_cast<const btConvexHullShape&>(shape);
        return std::min(r, impl.axisRadius(hull.getUnscaledPoints(), hull.getNumPoints(), axis));
    };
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
    impl.forEachCandidate(
        tf, searchRadius,
        [&](const btConvexShape& ms, const btConvexShape& f, std::size_t m, std::size_t fi) {
            // The signed distance sd of two convex sets is convex along a translation, so it stays above its
            // tangent: sd(s) >= sd(0) - s rate with rate = -n.v (n the unit normal from the fixed piece to the moving
            // one: GJK's when apart, EPA's when overlapping), less s spin r_m for the turn. The pair's depth stays
            // within depthLimit until (sd + depthLimit) / rate.
            btGjkEpaSolver2::sResults result;
            const double rm = pieceRadius(ms, m);
            double sd = 0.0, rate = velocity.norm() + spin * rm;  // EPA failed (touching): any way
            thread_local detail::PairMemo memo;  // test motions from one contact state all start there
            if (memo.distance(impl.id, tf, m, fi, result, [&](btGjkEpaSolver2::sResults& r) {
                    return detail::pairDistance(ms, tf, f, impl.identity, r);
                })) {
                sd = result.distance;
                // GJK's normal is the witnesses' difference over their distance: trusted only while that is not
                // down at the rounding of the coordinates (then the pair closes at most at the top speed).
                if (sd > kTrustedGap * tolerance_) rate = closing(tf.getBasis() * result.normal, rm);
            } else if (const SatTravel sat =
                           satTravel(impl, ms, tf, f, m, fi, tolerance_, depthLimit, negligible, closing, rm);
                       sat.known) {  // a resting contact, or a deep one, between two small polyhedra: no EPA
                travel = std::min(travel, sat.travel);
                return sat.travel >= 0.0;
            } else if (btGjkEpaSolver2::Penetration(&ms, tf, &f, impl.identity, detail::gjkGuess(tf, impl.identity),
                                                    result, false)) {
                sd = std::min(0.0, static_cast<double>(result.distance));
                if (-sd > tolerance_) {
                    travel = sd;
                    return false;
                }
                rate = closing(tf.getBasis() * result.normal, rm);
            }
            if (rate > negligible) travel = std::min(travel, std::max(0.0, (sd + depthLimit) / rate));
            return true;
        },
        beyondReach, spinAxis);
    return travel;
}

}  // namespace unbolt
