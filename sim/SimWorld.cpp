#include "sim/SimWorld.h"

#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <limits>

#include "core/Errors.h"

namespace unbolt::sim {

namespace ob = ompl::base;

const char* toString(SimStatus status) {
    switch (status) {
        case SimStatus::Ok:
            return "ok";
        case SimStatus::NonFinite:
            return "simulation-blew-up-nan";
        case SimStatus::Exploded:
            return "simulation-blew-up-energy";
    }
    return "unknown";
}

namespace {
btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
bool finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

/// A surface piece: one triangle of the part's mesh (simulated in the part's static triangle mesh).
bool surfaceTriangle(const ConvexPiece& piece) { return piece.flat() && piece.points.size() == 3; }

/// Bullet's contact-added hook for the surface meshes: a contact on a triangle near an edge it shares with a
/// neighbour gets a normal within the range of the two faces (Bullet's internal-edge utility), so a part sliding
/// across the seam of two coplanar triangles is not pushed back by the seam.
bool adjustInternalEdges(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int partId0, int index0,
                         const btCollisionObjectWrapper* w1, int partId1, int index1) {
    if (w1->getCollisionShape()->getShapeType() == TRIANGLE_SHAPE_PROXYTYPE)
        btAdjustInternalEdgeContacts(cp, w1, w0, partId1, index1, BT_TRIANGLE_CONVEX_DOUBLE_SIDED);
    else if (w0->getCollisionShape()->getShapeType() == TRIANGLE_SHAPE_PROXYTYPE) {
        // The utility expects the mesh as body B: flip the point's frame around the call.
        cp.m_normalWorldOnB = -cp.m_normalWorldOnB;
        std::swap(cp.m_positionWorldOnA, cp.m_positionWorldOnB);
        btAdjustInternalEdgeContacts(cp, w0, w1, partId0, index0, BT_TRIANGLE_CONVEX_DOUBLE_SIDED);
        std::swap(cp.m_positionWorldOnA, cp.m_positionWorldOnB);
        cp.m_normalWorldOnB = -cp.m_normalWorldOnB;
    }
    return true;
}
}  // namespace

/// A dispatcher that can leave out the moving part's pairs for one step (SimWorld::setClearance).
struct SkippingDispatcher : btCollisionDispatcher {
    using btCollisionDispatcher::btCollisionDispatcher;
    const btCollisionObject* moving = nullptr;
    bool skip = false;
    static void nearCallback(btBroadphasePair& pair, btCollisionDispatcher& d, const btDispatcherInfo& info) {
        auto& self = static_cast<SkippingDispatcher&>(d);
        const auto* a = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
        const auto* b = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
        if (self.skip && (a == self.moving || b == self.moving)) {
            // Proven clear by more than the step can travel: a point kept from an earlier step could not act.
            if (pair.m_algorithm) {
                btManifoldArray manifolds;
                pair.m_algorithm->getAllContactManifolds(manifolds);
                for (int i = 0; i < manifolds.size(); ++i) manifolds[i]->clearManifold();
            }
            return;
        }
        btCollisionDispatcher::defaultNearCallback(pair, d, info);
    }
};

struct SimWorld::Impl {
    double L = 1.0;       // scene scale: internal length = scene length / L
    Eigen::Vector3d c;    // rotation centre (scene units)
    btDefaultCollisionConfiguration config;
    std::unique_ptr<SkippingDispatcher> dispatcher;
    std::unique_ptr<btDbvtBroadphase> broadphase;
    std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
    std::unique_ptr<btDiscreteDynamicsWorld> world;
    std::vector<std::unique_ptr<btConvexHullShape>> hulls;
    std::vector<std::unique_ptr<btCompoundShape>> compounds;
    std::vector<std::unique_ptr<btTriangleMesh>> triangles;              // the fixed parts' surface triangles
    std::vector<std::unique_ptr<btBvhTriangleMeshShape>> meshes;        // ... as one static mesh per part
    std::vector<std::unique_ptr<btTriangleInfoMap>> edgeInfo;           // ... with their shared edges
    std::vector<std::unique_ptr<btRigidBody>> fixedBodies;
    std::unique_ptr<btRigidBody> moving;
    btVector3 localInertia{1, 1, 1};
    double margin = 0.0;  // internal units
    double ccdThreshold = 0.0;  // internal units: per-step displacement beyond which the sweep test runs
    btCompoundShape* movingShape = nullptr;

    /// Bullet's own CCD skips compound bodies (it sweeps a sphere only for convex shapes), so sweep every convex
    /// piece of the moving part along the step's motion; returns the fraction of the motion that is free.
    double sweptFraction(const btTransform& from, const btTransform& to) {
        struct Callback : btCollisionWorld::ClosestConvexResultCallback {
            const btCollisionObject* me;
            btVector3 motion;
            Callback(const btCollisionObject* m, const btVector3& a, const btVector3& b)
                : btCollisionWorld::ClosestConvexResultCallback(a, b), me(m), motion(b - a) {}
            btScalar addSingleResult(btCollisionWorld::LocalConvexResult& r, bool normalInWorld) override {
                if (r.m_hitCollisionObject == me) return 1;
                const btVector3 n = normalInWorld ? r.m_hitNormalLocal
                                                  : r.m_hitCollisionObject->getWorldTransform().getBasis() * r.m_hitNormalLocal;
                if (n.dot(motion) >= 0) return 1;  // sliding along or moving away from a touching wall: no impact
                return ClosestConvexResultCallback::addSingleResult(r, normalInWorld);
            }
        };
        double fraction = 1.0;
        for (int i = 0; i < movingShape->getNumChildShapes(); ++i) {
            const auto* child = static_cast<const btConvexShape*>(movingShape->getChildShape(i));
            const btTransform a = from * movingShape->getChildTransform(i), b = to * movingShape->getChildTransform(i);
            Callback cb(moving.get(), a.getOrigin(), b.getOrigin());
            world->convexSweepTest(child, a, b, cb, 0.0);
            if (cb.hasHit()) fraction = std::min(fraction, static_cast<double>(cb.m_closestHitFraction));
        }
        return fraction;
    }
    ob::State* a = nullptr;
    ob::State* b = nullptr;

    /// A compound whose contact points are dropped beyond `breaking` (internal units) instead of Bullet's global
    /// 0.02 (= 0.02 L here): a point kept that long after the pieces separated, sideways or apart, holds the part
    /// back where the gap is smaller (a lug under a ledge 0.1 mm above it could not turn or rise past it).
    struct Compound : btCompoundShape {
        Compound(int n, btScalar breaking) : btCompoundShape(true, n), breaking_(breaking) {}
        btScalar getContactBreakingThreshold(btScalar defaultFactor) const override {
            return breaking_ > 0 ? breaking_ : btCompoundShape::getContactBreakingThreshold(defaultFactor);
        }
        btScalar breaking_;
    };
    double breaking = 0.0;  // internal units; 0 = Bullet's default
    double edgeDistance = 0.0;  // internal units: a contact this close to a surface triangle's edge is an edge contact

    btCompoundShape* makeCompound(const Part& part, const Eigen::Vector3d& origin, bool polyhedral) {
        auto compound = std::make_unique<Compound>(static_cast<int>(part.pieces.size()), static_cast<btScalar>(breaking));
        for (const auto& piece : part.pieces) {
            auto hull = std::make_unique<btConvexHullShape>();
            for (const auto& p : piece.points) hull->addPoint(bt((p - origin) / L), false);
            hull->recalcLocalAabb();
            if (polyhedral && !piece.flat()) hull->initializePolyhedralFeatures();
            hull->setMargin(margin);
            compound->addChildShape(btTransform::getIdentity(), hull.get());
            hulls.push_back(std::move(hull));
        }
        compounds.push_back(std::move(compound));
        return compounds.back().get();
    }

    /// The flat pieces (surface triangles) of a fixed part as one static triangle mesh with its shared edges
    /// marked; nullptr when the part has none.
    btBvhTriangleMeshShape* makeSurfaceMesh(const Part& part) {
        auto mesh = std::make_unique<btTriangleMesh>(true, false);
        for (const auto& piece : part.pieces)
            if (surfaceTriangle(piece))
                mesh->addTriangle(bt(piece.points[0] / L), bt(piece.points[1] / L), bt(piece.points[2] / L), false);
        if (mesh->getNumTriangles() == 0) return nullptr;
        auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
        shape->setMargin(margin);
        auto info = std::make_unique<btTriangleInfoMap>();
        // Bullet's thresholds assume metre-sized scenes; ours are in units of L: a contact "hits an edge" within
        // SimOptions::edgeFraction tolerances of it, and vertices closer than 1e-9 L are one.
        info->m_edgeDistanceThreshold = static_cast<btScalar>(edgeDistance);
        info->m_equalVertexThreshold = static_cast<btScalar>(1e-18);
        btGenerateInternalEdgeInfo(shape.get(), info.get());
        triangles.push_back(std::move(mesh));
        edgeInfo.push_back(std::move(info));
        meshes.push_back(std::move(shape));
        return meshes.back().get();
    }
};

SimWorld::SimWorld(const ExtractionProblem& problem, const SimOptions& options)
    : problem_(problem), options_(options), impl_(std::make_unique<Impl>()) {
    if (!(options.dt > 0) || options.frameSkip < 1 || !(options.pushFraction > 0) || options.solverIterations < 1 ||
        !(options.marginFraction >= 0) || !(options.edgeFraction > 0))
        throw InputError("simulation options", "dt, frame skip, push fraction and solver iterations must be positive",
                         "use the defaults");
    Impl& m = *impl_;
    const Scene& scene = *problem.scene;
    m.L = problem.scale;
    m.c = scene.rotationCenter();
    m.margin = options.marginFraction * problem.tolerance / m.L;
    m.breaking = options.breakingFraction > 0 ? std::max(options.breakingFraction * problem.tolerance / m.L, options.breakingFloor)
                                              : 0.0;
    m.edgeDistance = options.edgeFraction * problem.tolerance / m.L;
    radius_ = scene.movingRadius();

    m.dispatcher = std::make_unique<SkippingDispatcher>(&m.config);
    m.dispatcher->setNearCallback(&SkippingDispatcher::nearCallback);
    m.broadphase = std::make_unique<btDbvtBroadphase>();
    m.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
    m.world = std::make_unique<btDiscreteDynamicsWorld>(m.dispatcher.get(), m.broadphase.get(), m.solver.get(), &m.config);
    m.world->setGravity(btVector3(0, 0, 0));
    btContactSolverInfo& info = m.world->getSolverInfo();
    info.m_numIterations = options.solverIterations;
    info.m_splitImpulse = 1;
    info.m_splitImpulsePenetrationThreshold = 0;  // every penetration is removed by split impulse (adds no energy)
    info.m_erp2 = options.erp;
    info.m_linearSlop = 0;
    info.m_restitution = 0;
    info.m_friction = 0;
    m.world->getDispatchInfo().m_useContinuous = true;

    auto addFixed = [&](btCollisionShape* shape, bool surface) {
        btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, shape);
        ci.m_friction = 0;
        ci.m_rollingFriction = 0;
        ci.m_spinningFriction = 0;
        ci.m_restitution = 0;
        auto body = std::make_unique<btRigidBody>(ci);
        // The seam correction in R^3 only: with a turning part it pushed the exported bayonet's lug 0.24 mm into
        // the groove (a turned contact's clamped normal is not the face's); its mesh there replays as is.
        if (surface && !problem.rotation)
            body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
        m.world->addRigidBody(body.get());
        m.fixedBodies.push_back(std::move(body));
    };
    for (std::size_t i = 1; i < scene.parts.size(); ++i) {
        const Part& part = scene.parts[i];
        btBvhTriangleMeshShape* surface = options.surfaceMeshes ? m.makeSurfaceMesh(part) : nullptr;
        if (surface) {
            gContactAddedCallback = adjustInternalEdges;  // the same function for every world (set, never reset)
            addFixed(surface, true);
            Part solid;  // the part's solid pieces stay convex hulls
            for (const auto& piece : part.pieces)
                if (!surfaceTriangle(piece)) solid.pieces.push_back(piece);
            if (!solid.pieces.empty()) addFixed(m.makeCompound(solid, Eigen::Vector3d::Zero(), options.polyhedralContacts), false);
        } else {
            addFixed(m.makeCompound(part, Eigen::Vector3d::Zero(), options.polyhedralContacts), false);
        }
    }
    btCompoundShape* shape = m.makeCompound(scene.moving(), m.c, options.polyhedralContacts);
    shape->calculateLocalInertia(mass(), m.localInertia);
    btRigidBody::btRigidBodyConstructionInfo ci(mass(), nullptr, shape, m.localInertia);
    ci.m_friction = 0;
    ci.m_rollingFriction = 0;
    ci.m_spinningFriction = 0;
    ci.m_restitution = 0;
    ci.m_linearDamping = 0;
    ci.m_angularDamping = 0;
    ci.m_linearSleepingThreshold = 0;
    ci.m_angularSleepingThreshold = 0;
    m.moving = std::make_unique<btRigidBody>(ci);
    m.moving->setActivationState(DISABLE_DEACTIVATION);
    if (!problem.rotation) m.moving->setAngularFactor(btVector3(0, 0, 0));
    double thinnest = std::numeric_limits<double>::infinity();
    for (const auto& piece : scene.moving().pieces) thinnest = std::min(thinnest, piece.thickness());
    const double ccd = options.ccdFraction * thinnest / m.L;
    m.moving->setCcdMotionThreshold(ccd);
    m.moving->setCcdSweptSphereRadius(0.5 * ccd);
    m.ccdThreshold = ccd;
    m.movingShape = shape;
    m.dispatcher->moving = m.moving.get();
    m.world->addRigidBody(m.moving.get());
    m.a = problem.si->allocState();
    m.b = problem.si->allocState();
    reset(Pose{});
}

SimWorld::~SimWorld() {
    Impl& m = *impl_;
    problem_.si->freeState(m.a);
    problem_.si->freeState(m.b);
    m.world->removeRigidBody(m.moving.get());
    for (auto& b : m.fixedBodies) m.world->removeRigidBody(b.get());
}

void SimWorld::reset(const Pose& pose) {
    Impl& m = *impl_;
    btTransform tf;
    const Eigen::Quaterniond q = pose.rotation.normalized();
    tf.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    tf.setOrigin(bt((m.c + pose.translation) / m.L));
    m.moving->setWorldTransform(tf);
    m.moving->setInterpolationWorldTransform(tf);
    m.moving->setLinearVelocity(btVector3(0, 0, 0));
    m.moving->setAngularVelocity(btVector3(0, 0, 0));
    m.moving->setInterpolationLinearVelocity(btVector3(0, 0, 0));
    m.moving->setInterpolationAngularVelocity(btVector3(0, 0, 0));
    m.moving->clearForces();
    m.moving->updateInertiaTensor();
    clearance_ = -1.0;
    // Contacts cached for the old pose would act at the new one.
    m.world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(m.moving->getBroadphaseHandle(),
                                                                             m.dispatcher.get());
    m.world->updateSingleAabb(m.moving.get());
}

void SimWorld::setVelocity(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
    impl_->moving->setLinearVelocity(bt(linear / impl_->L));
    impl_->moving->setAngularVelocity(problem_.rotation ? bt(angular) : btVector3(0, 0, 0));
}

Pose SimWorld::pose() const {
    const btTransform& tf = impl_->moving->getWorldTransform();
    Pose p;
    p.translation = eig(tf.getOrigin()) * impl_->L - impl_->c;
    if (problem_.rotation) {
        const btQuaternion q = tf.getRotation();
        p.rotation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
    }
    return p;
}

Eigen::Vector3d SimWorld::linearVelocity() const { return eig(impl_->moving->getLinearVelocity()) * impl_->L; }
Eigen::Vector3d SimWorld::angularVelocity() const { return eig(impl_->moving->getAngularVelocity()); }

double SimWorld::pushForce() const {
    // d = F T^2 / (2 m)  ->  F = 2 m d / T^2 with d = pushFraction L.
    const double T = frameTime();
    return 2.0 * mass() * options_.pushFraction * problem_.scale / (T * T);
}

double SimWorld::pushTorque() const {
    // Same for rotation about the axis of largest inertia (the hardest to turn).
    const double T = frameTime();
    const double I = impl_->localInertia.maxAxis() >= 0 ? impl_->localInertia[impl_->localInertia.maxAxis()] : 1.0;
    return 2.0 * I * problem_.scale * problem_.scale * options_.pushAngle / (T * T);
}

Eigen::Matrix3d SimWorld::inertiaWorld() const {
    const btMatrix3x3 inv = impl_->moving->getInvInertiaTensorWorld();
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m(i, j) = inv[i][j];
    if (!problem_.rotation) return Eigen::Matrix3d::Identity() * std::numeric_limits<double>::infinity();
    return m.inverse() * problem_.scale * problem_.scale;
}

SimStatus SimWorld::step(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
    Impl& m = *impl_;
    // Continuous collision detection: when this step would move the part more than the CCD threshold, sweep its
    // pieces and cut the step's velocity to the time of impact (contacts take over from there).
    const btVector3 v1 = m.moving->getLinearVelocity() + bt(force / m.L) * (options_.dt / mass());
    const btVector3 w1 = problem_.rotation
                             ? m.moving->getAngularVelocity() +
                                   m.moving->getInvInertiaTensorWorld() * bt(torque / (m.L * m.L)) * options_.dt
                             : btVector3(0, 0, 0);
    const double reach = (v1.length() + w1.length() * radius_ / m.L) * options_.dt;
    // Proven clear (setClearance): no piece can come within its margins of a fixed one in this step.
    m.dispatcher->skip = options_.clearSkipFactor > 0 && std::isfinite(reach) &&
                         clearance_ / m.L > options_.clearSkipFactor * reach + 2.0 * m.margin;
    clearance_ = -1.0;
    if (m.dispatcher->skip) ++skipped_;
    bool clamped = false;
    if (!m.dispatcher->skip && m.ccdThreshold > 0 && reach > m.ccdThreshold && std::isfinite(reach)) {
        const btTransform from = m.moving->getWorldTransform();
        btTransform to;
        btTransformUtil::integrateTransform(from, v1, w1, options_.dt, to);
        const double f = m.sweptFraction(from, to);
        if (f < 1.0) {
            m.moving->setLinearVelocity(v1 * f);
            m.moving->setAngularVelocity(w1 * f);
            clamped = true;
        }
    }
    if (!clamped) {
        m.moving->applyCentralForce(bt(force / m.L));
        if (problem_.rotation) m.moving->applyTorque(bt(torque / (m.L * m.L)));
    }
    m.world->stepSimulation(options_.dt, 0, options_.dt);
    ++steps_;
    lastImpulse_ = 0.0;
    lastDepth_ = 0.0;
    lastContacts_ = 0;
    const int n = m.dispatcher->getNumManifolds();
    for (int i = 0; i < n; ++i) {
        const btPersistentManifold* mf = m.dispatcher->getManifoldByIndexInternal(i);
        if (mf->getBody0() != m.moving.get() && mf->getBody1() != m.moving.get()) continue;
        for (int k = 0; k < mf->getNumContacts(); ++k) {
            const btManifoldPoint& pt = mf->getContactPoint(k);
            lastImpulse_ += pt.getAppliedImpulse();
            if (pt.getDistance() < 0) lastDepth_ = std::max(lastDepth_, -pt.getDistance() * m.L);
            if (pt.getDistance() <= 0) ++lastContacts_;
        }
    }
    const btTransform& tf = m.moving->getWorldTransform();
    const btVector3 v = m.moving->getLinearVelocity(), w = m.moving->getAngularVelocity();
    const btQuaternion q = tf.getRotation();
    if (!finite(tf.getOrigin()) || !finite(v) || !finite(w) || !std::isfinite(q.w()) || !finite(q.getAxis()))
        return SimStatus::NonFinite;
    if (v.length() > options_.blowupSpeed || w.length() > options_.blowupSpin) return SimStatus::Exploded;
    return SimStatus::Ok;
}

FrameResult SimWorld::frame(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
    Impl& m = *impl_;
    FrameResult out;
    stopMotion();
    Pose last = pose();
    problem_.setState(m.a, last);
    const double recordStep = options_.recordFraction * problem_.motionStep;
    const double radius = std::max(radius_, 1e-12 * problem_.scale);
    for (int k = 0; k < options_.frameSkip; ++k) {
        out.status = step(force, torque);
        ++out.steps;
        if (out.status != SimStatus::Ok) return out;
        const Pose p = pose();
        problem_.setState(m.b, p);
        if (!problem_.si->satisfiesBounds(m.b)) {
            out.leftBounds = true;
            return out;
        }
        const double moved = (p.translation - last.translation).norm() + radius * p.rotation.angularDistance(last.rotation);
        if (moved < recordStep && k + 1 < options_.frameSkip) continue;
        if (moved == 0.0) break;
        if (!problem_.si->isValid(m.b) || !problem_.si->checkMotion(m.a, m.b)) {
            out.invalid = true;
            return out;
        }
        out.poses.push_back(p);
        last = p;
        std::swap(m.a, m.b);
    }
    return out;
}

}  // namespace unbolt::sim
