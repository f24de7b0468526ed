#include "baselines/FclReference.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <atomic>

#include "core/DisassembledGoal.h"

namespace unbolt::baselines {

namespace ob = ompl::base;
namespace og = ompl::geometric;

struct FclMeshChecker::Impl {
    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> moving, fixed;
    Eigen::Vector3d center;
};

namespace {

/// One bounding-volume tree over the triangles of some meshes (OMPL.app merges the environment into one).
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvhOf(const std::vector<const Mesh*>& meshes) {
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    bvh->beginModel();
    for (const Mesh* m : meshes) {
        const std::vector<fcl::Vector3d> points(m->vertices.begin(), m->vertices.end());
        std::vector<fcl::Triangle> triangles;
        triangles.reserve(m->triangles.size());
        for (const auto& t : m->triangles)
            triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                                   static_cast<std::size_t>(t[2]));
        bvh->addSubModel(points, triangles);
    }
    bvh->endModel();
    return bvh;
}

}  // namespace

FclMeshChecker::FclMeshChecker(std::shared_ptr<const Scene> scene) : impl_(std::make_unique<Impl>()) {
    std::vector<const Mesh*> fixed;
    for (std::size_t i = 1; i < scene->parts.size(); ++i) fixed.push_back(&scene->parts[i].mesh);
    impl_->moving = bvhOf({&scene->moving().mesh});
    impl_->fixed = bvhOf(fixed);
    impl_->center = scene->rotationCenter();
}

FclMeshChecker::~FclMeshChecker() = default;

bool FclMeshChecker::collides(const Pose& pose) const {
    // x' = R (x - c) + c + t
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = pose.rotation.toRotationMatrix();
    tf.translation() = impl_->center + pose.translation - pose.rotation * impl_->center;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(impl_->moving.get(), tf, impl_->fixed.get(), fcl::Transform3d::Identity(), request, result);
    return result.isCollision();
}

class FclReferencePlanner::Validity : public ob::StateValidityChecker {
public:
    Validity(const ob::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene, bool rotation,
             std::shared_ptr<const CollisionChecker> counter)
        : ob::StateValidityChecker(si), checker_(std::move(scene)), rotation_(rotation), counter_(std::move(counter)) {}
    bool isValid(const ob::State* state) const override {
        checks_.fetch_add(1, std::memory_order_relaxed);
        counter_->countQueries(1);
        return si_->satisfiesBounds(state) && !checker_.collides(poseFromState(state, rotation_));
    }
    std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }

private:
    FclMeshChecker checker_;
    bool rotation_;
    std::shared_ptr<const CollisionChecker> counter_;
    mutable std::atomic<std::uint64_t> checks_{0};
};

namespace {

/// A fresh state space of the problem's kind and bounds (the problem's own carries its finer resolution).
ob::StateSpacePtr sameKindOfSpace(const ob::StateSpacePtr& space, bool rotation) {
    if (rotation) {
        auto se3 = std::make_shared<ob::SE3StateSpace>();
        se3->setBounds(space->as<ob::SE3StateSpace>()->getBounds());
        return se3;
    }
    auto rv = std::make_shared<ob::RealVectorStateSpace>(3);
    rv->setBounds(space->as<ob::RealVectorStateSpace>()->getBounds());
    return rv;
}

}  // namespace

FclReferencePlanner::FclReferencePlanner(const ob::SpaceInformationPtr& si, const ExtractionProblem& problem,
                                         FclPlannerKind kind)
    : ob::Planner(si, kind == FclPlannerKind::Bkpiece ? "BKPIECE1-FCL" : "RRTConnect-FCL"),
      scene_(problem.scene),
      counter_(problem.checker),
      rotation_(problem.rotation) {
    fclSi_ = std::make_shared<ob::SpaceInformation>(sameKindOfSpace(si->getStateSpace(), rotation_));
    validity_ = std::make_shared<Validity>(fclSi_, scene_, rotation_, counter_);
    fclSi_->setStateValidityChecker(validity_);
    fclSi_->setup();  // OMPL's defaults: resolution 0.01, DiscreteMotionValidator
    if (kind == FclPlannerKind::Bkpiece)
        inner_ = std::make_shared<og::BKPIECE1>(fclSi_);
    else
        inner_ = std::make_shared<og::RRTConnect>(fclSi_);
    params().include(inner_->params());
    specs_ = inner_->getSpecs();
}

FclReferencePlanner::~FclReferencePlanner() = default;

void FclReferencePlanner::setup() {
    ob::Planner::setup();
    const bool rotation = rotation_;
    innerPdef_ = std::make_shared<ob::ProblemDefinition>(fclSi_);
    innerPdef_->setGoal(std::make_shared<DisassembledGoal>(
        fclSi_, scene_, [rotation](const ob::State* st) { return poseFromState(st, rotation); }));
    inner_->setProblemDefinition(innerPdef_);
    inner_->setup();
}

ob::PlannerStatus FclReferencePlanner::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    if (!innerPdef_) setup();
    // The start states as the caller set them (the two spaces are of one kind: same coordinates).
    innerPdef_->clearStartStates();
    for (unsigned i = 0; i < pdef_->getStartStateCount(); ++i) {
        ob::ScopedState<> s(fclSi_);
        std::vector<double> reals;
        si_->getStateSpace()->copyToReals(reals, pdef_->getStartState(i));
        fclSi_->getStateSpace()->copyFromReals(s.get(), reals);
        innerPdef_->addStartState(s);
    }
    inner_->setProblemDefinition(innerPdef_);
    const ob::PlannerStatus status = inner_->solve(ptc);
    if (status != ob::PlannerStatus::EXACT_SOLUTION && status != ob::PlannerStatus::APPROXIMATE_SOLUTION) return status;
    auto* found = innerPdef_->getSolutionPath()->as<og::PathGeometric>();
    auto path = std::make_shared<og::PathGeometric>(si_);
    ob::State* s = si_->allocState();
    std::vector<double> reals;
    for (const ob::State* st : found->getStates()) {
        fclSi_->getStateSpace()->copyToReals(reals, st);
        si_->getStateSpace()->copyFromReals(s, reals);
        path->append(s);
    }
    si_->freeState(s);
    pdef_->addSolutionPath(path, status == ob::PlannerStatus::APPROXIMATE_SOLUTION,
                           innerPdef_->getSolutionDifference(), getName());
    return status;
}

void FclReferencePlanner::clear() {
    ob::Planner::clear();
    inner_->clear();
    if (innerPdef_) innerPdef_->clearSolutionPaths();
}

void FclReferencePlanner::getPlannerData(ob::PlannerData& data) const { inner_->getPlannerData(data); }

std::uint64_t FclReferencePlanner::stateChecks() const { return validity_->checks(); }

}  // namespace unbolt::baselines
