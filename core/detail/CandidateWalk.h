#pragma once
// Private to core/: CollisionChecker's walk over node pairs of its two piece trees (CollisionChecker.cpp).
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <LinearMath/btTransform.h>

#include <cstdint>
#include <vector>

#include "core/detail/PieceAxes.h"
#include "core/detail/PieceTree.h"

namespace unbolt::detail {

/// One descent of both piece trees at one pose of the moving part: `Checker` is CollisionChecker::Impl (the trees,
/// the pieces and their axes, the moving nodes' radii), `Skip` the query's rule (see Impl::forEachCandidate).
/// A node pair is skipped when one of these proves it further apart than `grow`: the boxes, the fixed node's slabs
/// against the moving node's oriented box (at a moving leaf its support points along the mean-normal slab), the
/// moving node's box axes and slabs against the fixed node's box, and at two leaves the triangle's edges and both
/// pieces' face normals; or when `skip(slab, down, up, radius)` says so for a slab that bounds every point of the
/// fixed node, given the moving node's extent [down, up] along the slab normal and its largest distance `radius`
/// from the rotation centre (from the line along `spinAxis` through it, when given).
template <typename Checker, typename Skip>
class CandidateWalk {
public:
    /// The moving tree node's box placed at the query's pose: an oriented box (world centre, local half sizes)
    /// and its world AABB.
    struct Placed {
        btVector3 center, half, lo, hi;
        double radius;  // largest distance of the node's points from the centre (or the spin axis)
    };

    CandidateWalk(const Checker& checker, const btTransform& tf, double grow, Skip& skip, const btVector3* spinAxis)
        : c_(checker), tf_(tf), basis_(tf.getBasis()), origin_(tf.getOrigin()), grow_(grow), skip_(skip),
          spinAxis_(spinAxis) {
        thread_local std::vector<Placed> placed;
        thread_local std::vector<std::uint64_t> stamp;
        thread_local std::uint64_t round = 0;
        ++round;
        if (static_cast<int>(placed.size()) < c_.movingTree.size()) {
            placed.resize(static_cast<std::size_t>(c_.movingTree.size()));
            stamp.resize(placed.size(), 0);
        }
        placed_ = &placed;
        stamp_ = &stamp;
        round_ = round;
    }

    /// Visits every candidate pair: `visit(movingShape, fixedShape, movingIndex, fixedIndex)` returns false to stop
    /// early. Returns false if stopped.
    template <typename Visit>
    bool run(Visit& visit) {
        thread_local std::vector<std::pair<int, int>> stack;
        auto sizeOf = [](const PieceTree::Node& n) { return (n.max - n.min).length2(); };
        stack.clear();
        stack.emplace_back(0, 0);
        while (!stack.empty()) {
            const auto [fi, mi] = stack.back();
            stack.pop_back();
            const PieceTree::Node& f = c_.fixedTree.node(fi);
            const PieceTree::Node& m = c_.movingTree.node(mi);
            if (prune(f, mi)) continue;
            if (f.piece >= 0 && m.piece >= 0) {
                if (pruneLeaves(f.piece, m.piece, place(mi).radius)) continue;
                if (!visit(*c_.moving[static_cast<std::size_t>(m.piece)], *c_.fixed[static_cast<std::size_t>(f.piece)],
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

private:
    const Placed& place(int mi) {
        Placed& p = (*placed_)[static_cast<std::size_t>(mi)];
        if ((*stamp_)[static_cast<std::size_t>(mi)] == round_) return p;
        (*stamp_)[static_cast<std::size_t>(mi)] = round_;
        const PieceTree::Node& m = c_.movingTree.node(mi);
        p.center = tf_(0.5 * (m.min + m.max));
        p.half = 0.5 * (m.max - m.min);
        const btVector3 ext(basis_[0].absolute().dot(p.half), basis_[1].absolute().dot(p.half),
                            basis_[2].absolute().dot(p.half));
        p.lo = p.center - ext;
        p.hi = p.center + ext;
        p.radius = c_.movingNodeRadius[static_cast<std::size_t>(mi)];
        if (spinAxis_) p.radius = std::min(p.radius, c_.boxAxisRadius(m.min, m.max, *spinAxis_));
        return p;
    }

    /// A node's extent along a direction n: the projection of its box, narrowed by its mean-normal slab (s, [lo, hi])
    /// when it has one: with n = a s + w, n.x = a (s.x) + w.x, the first term within a [lo, hi], the second
    /// within the box's projection on w (two patches of a curved wall facing each other: both thin that way).
    static void narrow(const btVector3& n, const btVector3& s, double slo, double shi, const btVector3& c,
                       const btVector3& half, const btMatrix3x3* rot, double& lo, double& hi) {
        const double a = n.dot(s);
        const btVector3 w = n - a * s;
        const btVector3 wl = rot ? w * *rot : w;  // w in the box's frame
        const double r = std::abs(wl.x()) * half.x() + std::abs(wl.y()) * half.y() + std::abs(wl.z()) * half.z();
        const double wc = w.dot(c);
        lo = std::max(lo, wc - r + std::min(a * slo, a * shi));
        hi = std::min(hi, wc + r + std::max(a * slo, a * shi));
    }

    /// The placed moving node (its oriented box and mean-normal slab) on a world direction.
    void movingExtent(const PieceTree::Node& m, const Placed& p, const btVector3& n, bool narrowed, double& down,
                      double& up) const {
        const btVector3 local = n * basis_;  // = basis^T n
        const double c = n.dot(p.center);
        const double h =
            std::abs(local.x()) * p.half.x() + std::abs(local.y()) * p.half.y() + std::abs(local.z()) * p.half.z();
        down = c - h;
        up = c + h;
        if (narrowed && m.exactSlabs > 0) {
            const PieceTree::Slab& s = m.slabs[0];
            const btVector3 sw = basis_ * s.normal;
            const double offset = sw.dot(origin_);
            narrow(n, sw, s.lo + offset, s.hi + offset, p.center, p.half, &basis_, down, up);
        }
    }

    /// The fixed node (its box and mean-normal slab) on a world direction.
    static void fixedExtent(const PieceTree::Node& f, const btVector3& n, bool narrowed, double& lo, double& hi) {
        const btVector3 c = 0.5 * (f.min + f.max), h = 0.5 * (f.max - f.min);
        const double r = std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() + std::abs(n.z()) * h.z();
        lo = n.dot(c) - r;
        hi = n.dot(c) + r;
        if (narrowed && f.exactSlabs > 0) narrow(n, f.slabs[0].normal, f.slabs[0].lo, f.slabs[0].hi, c, h, nullptr, lo, hi);
    }

    bool apart(const PieceTree::Slab& slab, double down, double up, double r) const {
        return down > slab.hi + grow_ || up < slab.lo - grow_ || skip_(slab, down, up, r);
    }

    /// The fixed node's slab k against the moving node (a moving piece: its support points along the exact slabs).
    bool fixedSlab(const PieceTree::Node& f, const PieceTree::Node& m, const Placed& p, const btConvexHullShape* shape,
                   int k) const {
        const PieceTree::Slab& slab = f.slabs[static_cast<std::size_t>(k)];
        double down, up;
        if (shape && k < f.exactSlabs) {
            // The moving piece's extent along the slab normal (support points, in its own frame).
            const btVector3 local = slab.normal * basis_;
            up = slab.normal.dot(tf_(shape->localGetSupportingVertexWithoutMargin(local)));
            down = slab.normal.dot(tf_(shape->localGetSupportingVertexWithoutMargin(-local)));
        } else {
            movingExtent(m, p, slab.normal, k < f.exactSlabs, down, up);  // its oriented box's (wider, so still sound)
        }
        return apart(slab, down, up, p.radius);
    }

    /// One of the moving node's own bounds (its box's axes and its slabs, placed) against the fixed node.
    bool movingBound(const PieceTree::Node& f, double r, const btVector3& localNormal, double lo, double hi,
                     bool narrowed) const {
        const btVector3 n = basis_ * localNormal;
        const double offset = n.dot(origin_);
        PieceTree::Slab slab{n, 0, 0};
        fixedExtent(f, n, narrowed, slab.lo, slab.hi);
        return apart(slab, lo + offset, hi + offset, r);
    }

    /// True when the node pair can be skipped.
    bool prune(const PieceTree::Node& f, int mi) {
        const PieceTree::Node& m = c_.movingTree.node(mi);
        const Placed& p = place(mi);
        const double r = p.radius;
        if (f.min.x() > p.hi.x() + grow_ || f.max.x() < p.lo.x() - grow_ || f.min.y() > p.hi.y() + grow_ ||
            f.max.y() < p.lo.y() - grow_ || f.min.z() > p.hi.z() + grow_ || f.max.z() < p.lo.z() - grow_)
            return true;
        const btConvexHullShape* shape = m.piece >= 0 ? c_.moving[static_cast<std::size_t>(m.piece)].get() : nullptr;
        // The fixed node's slabs (the mean normal's first) against the moving node.
        for (int k = 0; k < f.exactSlabs; ++k)
            if (fixedSlab(f, m, p, shape, k)) return true;
        for (int k = 0; k < m.exactSlabs; ++k)
            if (movingBound(f, r, m.slabs[static_cast<std::size_t>(k)].normal, m.slabs[static_cast<std::size_t>(k)].lo,
                            m.slabs[static_cast<std::size_t>(k)].hi, true))
                return true;
        for (int a = 0; a < 3; ++a) {
            btVector3 axis(0, 0, 0);
            axis[a] = 1;
            if (skip_(PieceTree::Slab{axis, f.min[a], f.max[a]}, p.lo[a], p.hi[a], r)) return true;
        }
        for (int k = f.exactSlabs; k < f.slabCount; ++k)
            if (fixedSlab(f, m, p, shape, k)) return true;
        return pruneByPieceAxes(f, m, p, shape);
    }

    /// prune's last tests: a fixed piece's face normals against an inner moving node, and the moving node's box axes,
    /// its other slabs and a moving piece's own face normals against the fixed node.
    bool pruneByPieceAxes(const PieceTree::Node& f, const PieceTree::Node& m, const Placed& p,
                          const btConvexHullShape* shape) const {
        const double r = p.radius;
        // A fixed piece against an inner moving node: also the piece's face normals (a triangle's plane and
        // in-plane edge normals), its exact extents against the moving node's (narrowed) oriented box.
        if (f.piece >= 0 && !shape)
            for (const PieceAxis& a : c_.fixedAxes[static_cast<std::size_t>(f.piece)].axes) {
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
            if (movingBound(f, r, axis, m.min[a], m.max[a], false)) return true;
        }
        for (int k = m.exactSlabs; k < m.slabCount; ++k) {
            const PieceTree::Slab& slab = m.slabs[static_cast<std::size_t>(k)];
            if (movingBound(f, r, slab.normal, slab.lo, slab.hi, false)) return true;
        }
        if (shape) {
            const auto& axes = c_.movingAxes[static_cast<std::size_t>(m.piece)].axes;
            if (axes.size() <= kNodePieceAxes)
                for (const PieceAxis& a : axes)
                    if (movingBound(f, r, a.n, a.lo, a.hi, false)) return true;
        }
        return false;
    }

    /// Two leaves: the triangle's edges, then both pieces' face normals (exact extents of both).
    bool pruneLeaves(int fp, int mp, double r) const {
        const btConvexHullShape& fs = *c_.fixed[static_cast<std::size_t>(fp)];
        const btConvexHullShape& ms = *c_.moving[static_cast<std::size_t>(mp)];
        if (outsideAnEdge(ms, tf_, fs, grow_)) return true;
        for (const PieceAxis& a : c_.movingAxes[static_cast<std::size_t>(mp)].axes) {
            PieceTree::Slab slab{basis_ * a.n, 0, 0};
            hullExtent(fs, slab.normal, slab.lo, slab.hi);
            const double offset = slab.normal.dot(origin_);
            if (apart(slab, a.lo + offset, a.hi + offset, r)) return true;
        }
        if (fs.getNumPoints() > 3)  // a flat fixed piece's axes were tested: its plane and outsideAnEdge
            for (const PieceAxis& a : c_.fixedAxes[static_cast<std::size_t>(fp)].axes) {
                double down, up;
                hullExtent(ms, a.n * basis_, down, up);
                const double offset = a.n.dot(origin_);
                if (apart(PieceTree::Slab{a.n, a.lo, a.hi}, down + offset, up + offset, r)) return true;
            }
        return false;
    }

    const Checker& c_;
    const btTransform& tf_;
    const btMatrix3x3 basis_;
    const btVector3 origin_;
    double grow_;
    Skip& skip_;
    const btVector3* spinAxis_;
    std::vector<Placed>* placed_;
    std::vector<std::uint64_t>* stamp_;
    std::uint64_t round_;
};

}  // namespace unbolt::detail
