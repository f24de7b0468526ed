#include "core/CollisionChecker.h"


#include <algorithm>
#include <limits>

#include "core/BulletShapes.h"
#include "core/Errors.h"

namespace unbolt {

using detail::makeHullShape;
using detail::toBt;

namespace {

/// A bounding-volume tree over the fixed pieces: each node bounds its pieces by an axis-aligned box and by a
/// slab, the range [lo, hi] of n . x over their points along the area-weighted mean normal n of their faces.
/// A curved wall's triangles lie in a thin slab (its sagitta) while their box is as thick as they are wide,
/// so a convex piece inside a finely tessellated bore is told apart from the whole wall in a few nodes: the
/// query time stays about constant as the tessellation gets finer. Median splits, O(P log P) to build.
class PieceTree {
public:
    struct Node {
        btVector3 min, max;
        btVector3 normal{0, 0, 0};  ///< unit, or zero: no slab
        double lo = 0, hi = 0;
        int left = -1, right = -1;  ///< children, or -1 for a leaf
        int piece = -1;             ///< a leaf's piece
    };

    void build(const std::vector<std::unique_ptr<btConvexHullShape>>& shapes) {
        shapes_ = &shapes;
        nodes_.clear();
        std::vector<int> order(shapes.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
        centroids_.resize(shapes.size());
        normals_.resize(shapes.size());
        units_.resize(shapes.size());
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            const btConvexHullShape& s = *shapes[i];
            btVector3 c(0, 0, 0);
            for (int k = 0; k < s.getNumPoints(); ++k) c += s.getUnscaledPoints()[k];
            centroids_[i] = c / std::max(1, s.getNumPoints());
            // Twice the area-weighted normal of a flat piece; a solid's faces sum to zero, so none.
            normals_[i] = s.getNumPoints() == 3 ? (s.getUnscaledPoints()[1] - s.getUnscaledPoints()[0])
                                                      .cross(s.getUnscaledPoints()[2] - s.getUnscaledPoints()[0])
                                                : btVector3(0, 0, 0);
            units_[i] = normals_[i].length2() > 0 ? normals_[i].normalized() : btVector3(0, 0, 0);
        }
        nodes_.reserve(2 * shapes.size());
        if (!shapes.empty()) build(order, 0, static_cast<int>(order.size()));
    }

    bool empty() const { return nodes_.empty(); }
    const Node& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }

private:
    int build(std::vector<int>& order, int begin, int end) {
        const int index = static_cast<int>(nodes_.size());
        nodes_.emplace_back();
        btVector3 lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300), cmin = lo, cmax = hi, normal(0, 0, 0);
        for (int i = begin; i < end; ++i) {
            const btConvexHullShape& s = *(*shapes_)[static_cast<std::size_t>(order[i])];
            for (int k = 0; k < s.getNumPoints(); ++k) {
                lo.setMin(s.getUnscaledPoints()[k]);
                hi.setMax(s.getUnscaledPoints()[k]);
            }
            cmin.setMin(centroids_[order[i]]);
            cmax.setMax(centroids_[order[i]]);
            normal += normals_[order[i]];
        }
        Node node;
        node.min = lo;
        node.max = hi;
        if (normal.length2() > 0) {
            node.normal = normal.normalized();
            node.lo = 1e300;
            node.hi = -1e300;
            for (int i = begin; i < end; ++i) {
                const btConvexHullShape& s = *(*shapes_)[static_cast<std::size_t>(order[i])];
                for (int k = 0; k < s.getNumPoints(); ++k) {
                    const double d = node.normal.dot(s.getUnscaledPoints()[k]);
                    node.lo = std::min(node.lo, d);
                    node.hi = std::max(node.hi, d);
                }
            }
        }
        if (end - begin == 1) {
            node.piece = order[begin];
            nodes_[index] = node;
            return index;
        }
        // Split at the median along the coordinate axis, or the normal component, whose halves lie in the
        // thinnest slabs (thickness along each half's mean normal, over the centroids; the widest centroid
        // axis when no half has a normal): a wall's coplanar triangles (one facet column of a CAD cylinder,
        // all its rings) stay together and are skipped as one flat slab.
        const int mid = begin + (end - begin) / 2;
        auto slab = [&](int from, int to) {
            btVector3 n(0, 0, 0);
            double area = 0;
            for (int i = from; i < to; ++i) {
                n += normals_[order[i]];
                area += normals_[order[i]].length();
            }
            if (n.length() <= 0.5 * area) return 1e300;  // facing every way: no useful slab
            n.normalize();
            double a = 1e300, b = -1e300;
            for (int i = from; i < to; ++i) {
                const double d = n.dot(centroids_[order[i]]);
                a = std::min(a, d);
                b = std::max(b, d);
            }
            return b - a;
        };
        const btVector3 spread = cmax - cmin;
        int best = spread.maxAxis();
        double thinnest = 1e300;
        for (int k = 0; k < 6; ++k) {
            const std::vector<btVector3>& key = k < 3 ? centroids_ : units_;
            const int axis = k % 3;
            std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                             [&](int a, int b) { return key[a][axis] < key[b][axis]; });
            const double thick = std::max(slab(begin, mid), slab(mid, end));
            if (thick < thinnest) {
                thinnest = thick;
                best = k;
            }
        }
        const std::vector<btVector3>& key = best < 3 ? centroids_ : units_;
        const int axis = best % 3;
        std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                         [&](int a, int b) { return key[a][axis] < key[b][axis]; });
        node.left = build(order, begin, mid);
        node.right = build(order, mid, end);
        nodes_[index] = node;
        return index;
    }

    const std::vector<std::unique_ptr<btConvexHullShape>>* shapes_ = nullptr;
    std::vector<btVector3> centroids_, normals_, units_;
    std::vector<Node> nodes_;
};

}  // namespace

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
    PieceTree fixedTree;
    Eigen::Vector3d center;
    btTransform identity = btTransform::getIdentity();

    /// Visits every (moving piece, fixed piece) pair whose AABBs overlap after growing by `grow` and whose
    /// slabs do not prove them further apart than `grow` (such a pair is separated, so it could only report
    /// "no penetration" and a distance above `grow`, which no query keeps).
    /// `visit(movingShape, fixedShape)` returns false to stop early. Returns false if stopped.
    template <typename Visit>
    bool forEachCandidate(const btTransform& tf, double grow, Visit&& visit) const {
        return forEachCandidate(tf, grow, visit, [](const PieceTree::Node&, double, double) { return false; });
    }

    /// The same, and a node is also skipped when `skip(node, down, up)` says so, given the moving piece's
    /// extent [down, up] along the node's slab normal.
    template <typename Visit, typename Skip>
    bool forEachCandidate(const btTransform& tf, double grow, Visit&& visit, Skip&& skip) const {
        thread_local std::vector<int> stack;
        if (fixedTree.empty()) return true;
        const btVector3 margin(grow, grow, grow);
        const btMatrix3x3& basis = tf.getBasis();
        for (const auto& shape : moving) {
            btVector3 lo, hi;
            shape->getAabb(tf, lo, hi);
            lo -= margin;
            hi += margin;
            stack.clear();
            stack.push_back(0);
            while (!stack.empty()) {
                const PieceTree::Node& node = fixedTree.node(stack.back());
                stack.pop_back();
                if (node.min.x() > hi.x() || node.max.x() < lo.x() || node.min.y() > hi.y() || node.max.y() < lo.y() ||
                    node.min.z() > hi.z() || node.max.z() < lo.z())
                    continue;
                if (!node.normal.isZero()) {
                    // The moving piece's extent along the slab normal (support points, in its own frame).
                    const btVector3 local = node.normal * basis;  // = basis^T normal
                    const double up = node.normal.dot(tf(shape->localGetSupportingVertexWithoutMargin(local)));
                    const double down = node.normal.dot(tf(shape->localGetSupportingVertexWithoutMargin(-local)));
                    if (down > node.hi + grow || up < node.lo - grow || skip(node, down, up)) continue;
                }
                if (node.piece >= 0) {
                    const btConvexHullShape& piece = *fixed[static_cast<std::size_t>(node.piece)];
                    if (outsideAnEdge(*shape, tf, piece, grow)) continue;
                    if (!visit(*shape, piece)) return false;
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
        for (const auto& piece : scene_->parts[i].pieces) impl_->fixed.push_back(makeHullShape(piece.points));
    impl_->fixedTree.build(impl_->fixed);
}

CollisionChecker::~CollisionChecker() = default;

bool CollisionChecker::isValid(const Pose& pose) const {
    queries_.fetch_add(1, std::memory_order_relaxed);
    const btTransform tf = detail::movingTransform(pose, impl_->center);
    // Boxes and slabs that overlap the piece by less than the tolerance (grow = -tolerance) are skipped: a
    // translation shorter than the tolerance separates every pair in them, so none is deeper than it. Near
    // a contact this keeps the tree walk from descending to every triangle of a finely tessellated wall.
    return impl_->forEachCandidate(tf, -tolerance_, [&](const btConvexShape& m, const btConvexShape& f) {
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
    // A node whose slab the piece lies in front of (or behind) cannot be reached sooner than that gap over the
    // approach rate along the slab normal: every pair in it has at least that much free travel.
    auto beyondReach = [&](const PieceTree::Node& node, double down, double up) {
        const double rate = -node.normal.dot(u);
        if (down > node.hi) return rate <= 0 || (down - node.hi) >= travel * rate;
        if (up < node.lo) return rate >= 0 || (node.lo - up) >= -travel * rate;
        return false;
    };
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
    }, beyondReach);
    return travel;
}

}  // namespace unbolt
