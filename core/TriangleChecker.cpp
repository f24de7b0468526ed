#include "core/TriangleChecker.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>
#include <fcl/narrowphase/detail/traversal/distance/mesh_distance_traversal_node.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "core/Errors.h"
#include "core/MeshQueries.h"

namespace unbolt {

namespace {

using Tri = std::array<Eigen::Vector3d, 3>;
using Model = fcl::BVHModel<fcl::OBBRSSd>;

/// Per triangle of a part's mesh: whether its component is closed, and whether it is internal (it lies
/// inside the part itself: two touching pieces' shared faces, e.g. the wedges of a built-in tube or the
/// objects `unbolt export` writes). Internal faces are not the part's boundary and take no part in the
/// verdict. A face is internal when points just in front of it (its centroid and three points towards its
/// corners, a hair along its outward normal) all lie inside another closed component of the same part.
struct Boundary {
    std::vector<char> closed, internal;
};

Boundary analyse(const Mesh& mesh) {
    // (The caller passes an outward-wound mesh: "behind" a face is the inside of its component.)
    const auto components = connectedComponents(mesh);
    const std::vector<int> compOf = componentOfTriangles(mesh);
    Boundary out;
    struct Comp {
        Mesh mesh;
        bool closed;
        Aabb box;
    };
    std::vector<Comp> comps;
    for (const auto& c : components) comps.push_back({c, isClosed(c), c.bounds()});
    const double hair = 1e-7 * std::max(mesh.bounds().largestExtent(), 1e-300);
    std::vector<MeshQueries> queries;
    queries.reserve(comps.size());
    for (const auto& c : comps) queries.emplace_back(c.mesh);
    out.closed.resize(mesh.triangles.size());
    out.internal.assign(mesh.triangles.size(), 0);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const int own = compOf[f];
        out.closed[f] = comps[static_cast<std::size_t>(own)].closed;
        if (comps.size() < 2) continue;
        const auto& t = mesh.triangles[f];
        const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        Eigen::Vector3d n = (b - a).cross(c - a);
        if (n.norm() < 1e-300) continue;
        n.normalize();
        const Eigen::Vector3d centroid = (a + b + c) / 3.0;
        bool covered = true;
        const std::array<Eigen::Vector3d, 4> probes{centroid, Eigen::Vector3d(0.8 * centroid + 0.2 * a),
                                                    Eigen::Vector3d(0.8 * centroid + 0.2 * b),
                                                    Eigen::Vector3d(0.8 * centroid + 0.2 * c)};
        for (const Eigen::Vector3d& q : probes) {
            const Eigen::Vector3d p = q + hair * n;
            bool inside = false;
            for (std::size_t k = 0; k < comps.size() && !inside; ++k) {
                if (static_cast<int>(k) == own || !comps[k].closed) continue;
                const Aabb& box = comps[k].box;
                if ((p.array() < box.min.array() - hair).any() || (p.array() > box.max.array() + hair).any()) continue;
                inside = queries[k].inside(p);
            }
            if (!inside) {
                covered = false;
                break;
            }
        }
        out.internal[f] = covered;
    }
    return out;
}

/// The part's boundary triangles (internal faces removed), with their closed flags.
Mesh boundaryOf(const Mesh& given, std::vector<char>& closed) {
    const Mesh mesh = orientOutward(given);  // built-in parts are not repaired at load: wind them here
    const Boundary b = analyse(mesh);
    Mesh out;
    out.vertices = mesh.vertices;
    closed.clear();
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        if (b.internal[f]) continue;
        out.triangles.push_back(mesh.triangles[f]);
        closed.push_back(b.closed[f]);
    }
    return out;
}

std::shared_ptr<Model> buildModel(const Mesh& mesh) {
    auto model = std::make_shared<Model>();
    std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
    model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
    model->addSubModel(points, triangles);
    model->endModel();
    return model;
}

/// Deepest reach of triangle `x` behind triangle `y` within y's prism. Returns {behind, front}: the
/// largest distance of x's clipped part on y's inner side and on its outer side.
std::pair<double, double> reach(const Tri& x, const Tri& y) {
    Eigen::Vector3d n = (y[1] - y[0]).cross(y[2] - y[0]);
    const double len = n.norm();
    if (len < 1e-300) return {0.0, 0.0};
    n /= len;
    // Clip x by the three side planes of y's prism (Sutherland-Hodgman).
    std::vector<Eigen::Vector3d> poly(x.begin(), x.end()), next;
    for (int e = 0; e < 3 && !poly.empty(); ++e) {
        const Eigen::Vector3d& a = y[e];
        const Eigen::Vector3d& b = y[(e + 1) % 3];
        Eigen::Vector3d inward = n.cross(b - a);  // points into y (counter-clockwise about n)
        auto side = [&](const Eigen::Vector3d& p) { return inward.dot(p - a); };
        next.clear();
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const Eigen::Vector3d& p = poly[i];
            const Eigen::Vector3d& q = poly[(i + 1) % poly.size()];
            const double sp = side(p), sq = side(q);
            if (sp >= 0) next.push_back(p);
            if ((sp >= 0) != (sq >= 0)) next.push_back(p + (q - p) * (sp / (sp - sq)));
        }
        poly.swap(next);
    }
    double behind = 0.0, front = 0.0;
    for (const auto& p : poly) {
        const double d = n.dot(p - y[0]);
        behind = std::max(behind, -d);
        front = std::max(front, d);
    }
    return {behind, front};
}

/// The candidate separating axes of two triangles (unnormalised): both normals, then the nine edge cross products.
std::array<Eigen::Vector3d, 11> separatingAxes(const Tri& a, const Tri& b) {
    std::array<Eigen::Vector3d, 11> axes;
    int n = 0;
    axes[n++] = (a[1] - a[0]).cross(a[2] - a[0]);
    axes[n++] = (b[1] - b[0]).cross(b[2] - b[0]);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) axes[n++] = (a[(i + 1) % 3] - a[i]).cross(b[(j + 1) % 3] - b[j]);
    return axes;
}

/// The shortest translation that separates the two triangles (separating-axis theorem over the 11 axes of
/// two triangles: both normals and the nine edge cross products). It never exceeds the penetration depth of
/// any convex solids the triangles bound, so on an exact decomposition the verdict never reads deeper than
/// the pieces did.
double separationDepth(const Tri& a, const Tri& b) {
    const std::array<Eigen::Vector3d, 11> axes = separatingAxes(a, b);
    const double scale = axes[0].norm() + axes[1].norm() + 1e-300;
    double smallest = std::numeric_limits<double>::infinity();
    for (const auto& axis : axes) {
        const double len = axis.norm();
        if (len < 1e-12 * scale) continue;  // parallel edges: no axis
        const Eigen::Vector3d u = axis / len;
        double alo = std::numeric_limits<double>::infinity(), ahi = -alo, blo = alo, bhi = -alo;
        for (const auto& p : a) {
            alo = std::min(alo, u.dot(p));
            ahi = std::max(ahi, u.dot(p));
        }
        for (const auto& p : b) {
            blo = std::min(blo, u.dot(p));
            bhi = std::max(bhi, u.dot(p));
        }
        smallest = std::min(smallest, std::max(0.0, std::min(ahi - blo, bhi - alo)));
    }
    return std::isfinite(smallest) ? smallest : 0.0;
}


/// FCL's distance traversal turned into a range query: every triangle pair whose bounding volumes (OBBRSS) come
/// within `range` is visited, except volumes apart (distance c > 0: nothing in them crosses) that cannot limit
/// the travel found so far: no pair c apart gets deeper than `limit` before (c + limit) / speed.
template <typename Visit>
class RangeNode : public fcl::detail::MeshDistanceTraversalNodeOBBRSS<double> {
public:
    RangeNode(double range, double limit, double speed, const double& travel, Visit& visit)
        : range_(range), limit_(limit), speed_(speed), travel_(travel), visit_(visit) {}
    void preprocess() override {}   // (FCL seeds its best distance from one pair here: not wanted)
    void postprocess() override {}
    bool canStop(double c) const override { return c > range_ || (c > 0 && c + limit_ >= travel_ * speed_); }
    void leafTesting(int b1, int b2) const override {
        visit_(this->model1->getBV(b1).primitiveId(), this->model2->getBV(b2).primitiveId());
    }

private:
    double range_, limit_, speed_;
    const double& travel_;
    Visit& visit_;
};

/// The motion of the moving part from a pose, per unit of its parameter s: the rotation centre translates by
/// v, the part turns at the constant world angular velocity w about it.
struct Motion {
    Eigen::Vector3d v, w, axis;  ///< axis: w's direction (zero when w is)
    double spin;                 ///< |w|
};

/// Largest s >= 0 with g - rate s - k s^2 >= -limit (k >= 0), infinity when it holds for every s, -1 when it
/// fails at s = 0.
double gapTravel(double g, double rate, double k, double limit) {
    const double c = g + limit;
    if (c < 0) return -1.0;
    if (k <= 0) return rate > 0 ? c / rate : std::numeric_limits<double>::infinity();
    const double root = std::sqrt(rate * rate + 4 * k * c);
    return rate < 0 ? (root - rate) / (2 * k) : (root + rate > 0 ? 2 * c / (root + rate) : 0.0);
}

/// How far along `m` the pair (moving a, its vertices' offsets `off` from the moving rotation centre; fixed
/// b) provably stays within `limit` of depth: the best of its separating axes (see contactTravel). Sets
/// `crossing` when no axis separates the pair at s = 0.
double pairTravel(const Tri& a, const Tri& off, const Tri& b, const Motion& m, double limit, bool& crossing) {
    const std::array<Eigen::Vector3d, 11> axes = separatingAxes(a, b);
    const double scale = axes[0].norm() + axes[1].norm() + 1e-300;  // as separationDepth skips axes
    // A vertex's offset turns on a circle of radius |off_perp| about the axis: its projection on u has second
    // derivative at most |off_perp| |u_perp| spin^2 (per unit s^2, u_perp: u across the axis).
    double perp = 0.0;
    for (const auto& o : off) perp = std::max(perp, (o - o.dot(m.axis) * m.axis).norm());
    const double k0 = 0.5 * perp * m.spin * m.spin;
    std::array<Eigen::Vector3d, 3> vel;  // each vertex's velocity at s = 0
    for (int i = 0; i < 3; ++i) vel[static_cast<std::size_t>(i)] = m.v + m.w.cross(off[static_cast<std::size_t>(i)]);
    double best = -1.0;
    crossing = true;
    for (const auto& axis : axes) {
        const double len = axis.norm();
        if (len < 1e-12 * scale) continue;
        const Eigen::Vector3d u = axis / len;
        // Only u's part across the turn's axis sees the circle: a turn about u itself keeps every projection.
        const double k = k0 * (u - u.dot(m.axis) * m.axis).norm();
        double alo = std::numeric_limits<double>::infinity(), ahi = -alo, blo = alo, bhi = -alo, vlo = alo, vhi = -alo;
        for (int i = 0; i < 3; ++i) {
            const double p = u.dot(a[static_cast<std::size_t>(i)]), q = u.dot(b[static_cast<std::size_t>(i)]);
            const double r = u.dot(vel[static_cast<std::size_t>(i)]);
            alo = std::min(alo, p);
            ahi = std::max(ahi, p);
            blo = std::min(blo, q);
            bhi = std::max(bhi, q);
            vlo = std::min(vlo, r);
            vhi = std::max(vhi, r);
        }
        if (alo - bhi > 0 || blo - ahi > 0) crossing = false;
        // a above b along u: its lowest vertex comes down at most at -vlo; below: its highest goes up at vhi.
        best = std::max({best, gapTravel(alo - bhi, -vlo, k, limit), gapTravel(blo - ahi, vhi, k, limit)});
    }
    return best;
}

}  // namespace

double trianglePairDepth(const Tri& a, bool aClosed, const Tri& b, bool bClosed) {
    // How deep a reaches into b (b's inside, or either side of an open b), and b into a; no more than the
    // shortest translation that separates them.
    const auto [aBehind, aFront] = reach(a, b);
    const auto [bBehind, bFront] = reach(b, a);
    const double aIntoB = bClosed ? aBehind : std::min(aBehind, aFront);
    const double bIntoA = aClosed ? bBehind : std::min(bBehind, bFront);
    return std::min({aIntoB, bIntoA, separationDepth(a, b)});
}

struct TriangleChecker::Impl {
    Mesh moving, fixed;
    std::vector<char> movingClosed, fixedClosed;
    std::shared_ptr<Model> movingModel, fixedModel;
    Eigen::Vector3d center;
    std::vector<Tri> movingTris, fixedTris;  ///< moving: offsets from `center` in the assembled pose
    double movingRadius = 0.0;  ///< largest vertex offset from `center`
    double pad = 0.0;           ///< added to the pruning distance, above the rounding of the coordinates

    fcl::Transform3d transform(const Pose& pose) const {
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.linear() = pose.rotation.toRotationMatrix();
        tf.translation() = center + pose.translation - pose.rotation * center;
        return tf;
    }

    /// Calls visit(movingTriangle, fixedTriangle) for every crossing pair; visit returns false to stop.
    template <typename Visit>
    void forEachCrossing(const Pose& pose, Visit&& visit) const {
        const fcl::Transform3d tf = transform(pose);
        fcl::CollisionRequestd request(std::numeric_limits<int>::max(), false);
        fcl::CollisionResultd result;
        fcl::collide(movingModel.get(), tf, fixedModel.get(), fcl::Transform3d::Identity(), request, result);
        for (std::size_t i = 0; i < result.numContacts(); ++i) {
            const auto& c = result.getContact(i);
            const auto& tm = moving.triangles[static_cast<std::size_t>(c.b1)];
            const auto& tfx = fixed.triangles[static_cast<std::size_t>(c.b2)];
            const Tri a{tf * moving.vertices[tm[0]], tf * moving.vertices[tm[1]], tf * moving.vertices[tm[2]]};
            const Tri b{fixed.vertices[tfx[0]], fixed.vertices[tfx[1]], fixed.vertices[tfx[2]]};
            if (!visit(a, movingClosed[static_cast<std::size_t>(c.b1)], b, fixedClosed[static_cast<std::size_t>(c.b2)]))
                return;
        }
    }
};

TriangleChecker::TriangleChecker(std::shared_ptr<const Scene> scene, double penetrationTolerance)
    : scene_(std::move(scene)), tolerance_(penetrationTolerance), impl_(std::make_unique<Impl>()) {
    if (!scene_) throw InputError("triangle checker", "no scene given");
    if (!(tolerance_ > 0) || !std::isfinite(tolerance_))
        throw InputError("penetration tolerance", "must be a positive finite number, got " + std::to_string(tolerance_));
    impl_->moving = boundaryOf(scene_->moving().mesh, impl_->movingClosed);
    for (std::size_t i = 1; i < scene_->parts.size(); ++i) {
        std::vector<char> closed;
        impl_->fixed.append(boundaryOf(scene_->parts[i].mesh, closed));
        impl_->fixedClosed.insert(impl_->fixedClosed.end(), closed.begin(), closed.end());
    }
    if (impl_->moving.empty() || impl_->fixed.empty())
        throw InputError(scene_->name.empty() ? "scene" : scene_->name, "a part has no triangles",
                         "every part needs its triangle mesh for the final check");
    impl_->movingModel = buildModel(impl_->moving);
    impl_->fixedModel = buildModel(impl_->fixed);
    impl_->center = scene_->rotationCenter();
    auto trianglesOf = [](const Mesh& mesh, const Eigen::Vector3d& origin) {
        std::vector<Tri> out;
        out.reserve(mesh.triangles.size());
        for (const auto& t : mesh.triangles)
            out.push_back({mesh.vertices[t[0]] - origin, mesh.vertices[t[1]] - origin, mesh.vertices[t[2]] - origin});
        return out;
    };
    impl_->movingTris = trianglesOf(impl_->moving, impl_->center);
    impl_->fixedTris = trianglesOf(impl_->fixed, Eigen::Vector3d::Zero());
    for (const auto& t : impl_->movingTris)
        for (const auto& p : t) impl_->movingRadius = std::max(impl_->movingRadius, p.norm());
    impl_->pad = 1e-9 * std::max(scene_->scale(), 1e-300);
}

TriangleChecker::~TriangleChecker() = default;

double TriangleChecker::penetrationDepth(const Pose& pose) const {
    double deepest = 0.0;
    impl_->forEachCrossing(pose, [&](const Tri& a, bool ac, const Tri& b, bool bc) {
        const double d = trianglePairDepth(a, ac, b, bc);
        deepest = std::max(deepest, d);
        return true;
    });
    return deepest;
}

double TriangleChecker::distance(const Pose& pose, double relativeError) const {
    fcl::DistanceRequestd request;
    request.rel_err = relativeError;
    fcl::DistanceResultd result;
    const double d = fcl::distance(impl_->movingModel.get(), impl_->transform(pose), impl_->fixedModel.get(),
                                   fcl::Transform3d::Identity(), request, result);
    return std::max(0.0, d) / (1.0 + relativeError);
}

bool TriangleChecker::touches(const Pose& pose) const {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(impl_->movingModel.get(), impl_->transform(pose), impl_->fixedModel.get(),
                 fcl::Transform3d::Identity(), request, result);
    return result.isCollision();
}

std::size_t TriangleChecker::crossingPairs(const Pose& pose) const {
    std::size_t n = 0;
    impl_->forEachCrossing(pose, [&](const Tri&, bool, const Tri&, bool) {
        ++n;
        return true;
    });
    return n;
}

}  // namespace unbolt

namespace unbolt {

TriangleChecker::Travel TriangleChecker::contactTravel(const Pose& pose, const Eigen::Vector3d& velocity,
                                                       const Eigen::Vector3d& angularVelocity, double searchRadius,
                                                       double depthLimit) const {
    const Impl& impl = *impl_;
    Motion m{velocity, angularVelocity, Eigen::Vector3d::Zero(), angularVelocity.norm()};
    if (m.spin > 0) m.axis = angularVelocity / m.spin;
    const Eigen::Matrix3d rot = pose.rotation.toRotationMatrix();
    const Eigen::Vector3d origin = impl.center + pose.translation;  // the moving rotation centre
    const double speed = velocity.norm() + m.spin * impl.movingRadius;  // no point moves faster
    Travel out;
    // Pairs not examined are more than searchRadius apart: none gets deeper than depthLimit sooner than this.
    out.travel = speed > 0 ? (searchRadius + depthLimit) / speed : std::numeric_limits<double>::infinity();
    bool proved = true;
    auto visit = [&](int mi, int fi) {
        const auto mt = static_cast<std::size_t>(mi), ft = static_cast<std::size_t>(fi);
        const Tri& local = impl.movingTris[mt];
        const Tri off{rot * local[0], rot * local[1], rot * local[2]};
        const Tri a{origin + off[0], origin + off[1], origin + off[2]};
        const Tri& b = impl.fixedTris[ft];
        bool crossing = false;
        const double t = pairTravel(a, off, b, m, depthLimit, crossing);
        if (crossing) out.depth = std::max(out.depth, trianglePairDepth(a, impl.movingClosed[mt], b, impl.fixedClosed[ft]));
        if (t < 0) proved = false;
        out.travel = std::min(out.travel, std::max(0.0, t));
    };
    RangeNode<decltype(visit)> node(searchRadius + impl.pad, depthLimit + impl.pad, speed, out.travel, visit);
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::detail::initialize(node, *impl.movingModel, impl.transform(pose), *impl.fixedModel, fcl::Transform3d::Identity(),
                            request, result);
    fcl::detail::distance(&node, nullptr, 2);
    if (!proved) out.travel = 0.0;
    return out;
}

}  // namespace unbolt
