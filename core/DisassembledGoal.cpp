#include "core/DisassembledGoal.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include "core/BulletShapes.h"

namespace unbolt {

struct DisassembledGoal::Hulls {
    std::unique_ptr<btConvexHullShape> moving;
    std::unique_ptr<btConvexHullShape> fixed;
    Aabb fixedBox;      ///< the fixed parts' mesh bounds (the nesting test)
    Aabb fixedHullBox;  ///< the fixed hull's box (the prefilter: it holds every fixed point, pieces included)
    Eigen::Vector3d center;
    double radius = 0.0;  ///< Scene::movingRadius(), kept (it is O(vertices))
    double scale = 0.0;   ///< Scene::scale(), kept (O(vertices) too: not worth a pass per goal test)
};

namespace {
std::vector<Eigen::Vector3d> allPoints(const Part& part) {
    std::vector<Eigen::Vector3d> pts = part.mesh.vertices;
    for (const auto& piece : part.pieces) pts.insert(pts.end(), piece.points.begin(), piece.points.end());
    return pts;
}
}  // namespace

DisassembledGoal::DisassembledGoal(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene,
                                   PoseOf poseOf)
    : ompl::base::GoalSampleableRegion(si), scene_(std::move(scene)), poseOf_(std::move(poseOf)),
      hulls_(std::make_unique<Hulls>()) {
    setThreshold(0.0);
    hulls_->moving = detail::makeHullShape(ConvexPiece::fromPoints(allPoints(scene_->moving())).points);
    std::vector<Eigen::Vector3d> fixedPoints;
    for (std::size_t i = 1; i < scene_->parts.size(); ++i) {
        auto pts = allPoints(scene_->parts[i]);
        fixedPoints.insert(fixedPoints.end(), pts.begin(), pts.end());
    }
    hulls_->fixed = detail::makeHullShape(ConvexPiece::fromPoints(fixedPoints).points);
    hulls_->fixedBox = scene_->fixedBounds();
    btVector3 lo, hi;
    hulls_->fixed->getAabbSlow(btTransform::getIdentity(), lo, hi);
    hulls_->fixedHullBox.add(detail::toEigen(lo));
    hulls_->fixedHullBox.add(detail::toEigen(hi));
    hulls_->center = scene_->rotationCenter();
    hulls_->radius = scene_->movingRadius();
    hulls_->scale = scene_->scale();
}

DisassembledGoal::~DisassembledGoal() = default;

namespace {
/// Hull gap (negative = penetration depth) and bounding-box nesting of the posed moving part.
struct HullTest {
    double gap = 0.0;     ///< exact when the hulls are within the box prefilter, else a lower bound (> 0)
    bool nested = false;  ///< only evaluated where it can matter: gap above the touching threshold
};
}  // namespace

/// The goal test on evaluated hulls; touching (gap within 1e-9 L) is not disassembled.
static bool disassembled(const HullTest& t, double scale) { return t.gap > 1e-9 * scale && !t.nested; }

/// Evaluates the hulls as far as the verdict (and, with `depth`, the penetration depth) needs:
/// 1. the moving hull's cached local box, transformed (a superset of its posed box), apart from the fixed
///    hull's box by more than the touching threshold: disassembled (disjoint boxes cannot nest), no GJK;
/// 2. GJK distance; overlapping hulls are not disassembled whatever the boxes, so EPA runs only for `depth`;
/// 3. the exact posed box (6 support passes) for the nesting test, only for hulls that are apart.
static HullTest evaluateHulls(const DisassembledGoal::Hulls& hulls, const Pose& pose, double scale, bool depth) {
    HullTest out;
    const btTransform tf = detail::movingTransform(pose, hulls.center);
    btVector3 lo, hi;
    hulls.moving->getAabb(tf, lo, hi);
    const Eigen::Vector3d boxGap = (hulls.fixedHullBox.min - detail::toEigen(hi))
                                       .cwiseMax(detail::toEigen(lo) - hulls.fixedHullBox.max);
    if (boxGap.maxCoeff() > 1e-9 * scale) {
        out.gap = boxGap.maxCoeff();
        return out;
    }
    const btTransform id = btTransform::getIdentity();
    btGjkEpaSolver2::sResults result;
    const btVector3 guess = tf.getOrigin() + btVector3(1e-9, 0, 0);
    if (btGjkEpaSolver2::Distance(hulls.moving.get(), tf, hulls.fixed.get(), id, guess, result)) {
        out.gap = result.distance;
    } else {
        if (depth && btGjkEpaSolver2::Penetration(hulls.moving.get(), tf, hulls.fixed.get(), id, guess, result, false))
            out.gap = std::min(result.distance, 0.0);
        return out;  // overlapping (or touching): gap <= 0
    }
    if (out.gap > 1e-9 * scale) {
        hulls.moving->getAabbSlow(tf, lo, hi);
        Aabb movingBox;
        movingBox.add(detail::toEigen(lo));
        movingBox.add(detail::toEigen(hi));
        out.nested = movingBox.contains(hulls.fixedBox) || hulls.fixedBox.contains(movingBox);
    }
    return out;
}

double DisassembledGoal::distanceGoal(const ompl::base::State* st) const {
    // 0 inside the goal; outside it, the hull penetration depth plus a small positive floor (1e-6 L),
    // so OMPL's `distance <= threshold (0)` test agrees with isDisassembled().
    const HullTest t = evaluateHulls(*hulls_, poseOf_(st), hulls_->scale, true);
    if (disassembled(t, hulls_->scale)) return 0.0;
    return std::max(0.0, -t.gap) + 1e-6 * hulls_->scale;
}

double DisassembledGoal::displacementToGoal(const ompl::base::State* st, bool* satisfied) const {
    const HullTest t = evaluateHulls(*hulls_, poseOf_(st), hulls_->scale, true);
    if (satisfied) *satisfied = disassembled(t, hulls_->scale);
    return std::max(0.0, -t.gap);
}

double DisassembledGoal::sweep(const ompl::base::State* a, const ompl::base::State* b) const {
    return pointTravel(poseOf_(a), poseOf_(b), hulls_->radius);
}

bool DisassembledGoal::isSatisfied(const ompl::base::State* st, double* distance) const {
    if (!distance) return isSatisfied(st);  // no depth wanted: no EPA
    const double d = distanceGoal(st);
    if (distance) *distance = d;
    return d <= 0.0;
}

bool DisassembledGoal::isDisassembled(const Pose& pose) const {
    return disassembled(evaluateHulls(*hulls_, pose, hulls_->scale, false), hulls_->scale);
}

bool DisassembledGoal::isSatisfied(const ompl::base::State* st) const { return isDisassembled(poseOf_(st)); }

void DisassembledGoal::sampleGoal(ompl::base::State* st) const {
    std::lock_guard<std::mutex> lock(samplerMutex_);
    if (!sampler_) sampler_ = si_->allocStateSampler();
    ompl::base::State* fallback = si_->allocState();
    bool haveFallback = false;
    for (unsigned int i = 0; i < maxAttempts_; ++i) {
        sampler_->sampleUniform(st);
        if (!isSatisfied(st)) continue;
        if (si_->isValid(st)) {
            si_->freeState(fallback);
            return;
        }
        if (!haveFallback) {
            si_->copyState(fallback, st);
            haveFallback = true;
        }
    }
    if (haveFallback) si_->copyState(st, fallback);  // a goal state, though not collision-free
    si_->freeState(fallback);
}

unsigned int DisassembledGoal::maxSampleCount() const { return std::numeric_limits<unsigned int>::max(); }

}  // namespace unbolt
