#pragma once
// The reference users pick instead (OMPL.app's rigid-body setup): an OMPL planner on FCL's discrete mesh-mesh
// collision check of the ORIGINAL triangles, motions checked at states spaced by OMPL's default resolution
// (1 % of the space's maximum extent, DiscreteMotionValidator). That check is unsound (a motion may step over a
// wall thinner than the spacing), so its paths go through the same final verdict as every planner's (`unbolt
// plan` re-validates them on the triangles); one that fails it is not solved.
#include <ompl/base/Planner.h>

#include <memory>
#include <string>

#include "core/Problem.h"

namespace unbolt::baselines {

/// FCL mesh-mesh collision (OBBRSS bounding-volume trees, as OMPL.app builds them) between the moving part's
/// triangles and all fixed parts' triangles: a pose is in collision when any two triangles touch or cross.
class FclMeshChecker {
public:
    explicit FclMeshChecker(std::shared_ptr<const Scene> scene);
    ~FclMeshChecker();
    FclMeshChecker(const FclMeshChecker&) = delete;
    FclMeshChecker& operator=(const FclMeshChecker&) = delete;
    bool collides(const Pose& pose) const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

/// Which OMPL planner runs on the FCL check.
enum class FclPlannerKind { Bkpiece, RrtConnect };

/// An ompl::base::Planner on the problem's space information (so it plugs into the registry, the CLI and the
/// bench like any planner) that plans with an inner OMPL planner on its own space information: a fresh state
/// space of the same kind and bounds, FCL validity, OMPL's default resolution and motion validator, the
/// disassembled goal sampled on that check. The inner planner keeps OMPL's defaults (range and projection from
/// SelfConfig, as OMPL.app's SimpleSetup configures them); its parameters are this planner's. A path is
/// copied into the problem definition as found: the caller re-validates it. Every FCL state check is counted
/// on the problem's collision checker (`--max-checks` and the reports cover them).
class FclReferencePlanner : public ompl::base::Planner {
public:
    FclReferencePlanner(const ompl::base::SpaceInformationPtr& si, const ExtractionProblem& problem, FclPlannerKind kind);
    ~FclReferencePlanner() override;

    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    /// FCL state checks made so far (all solves since construction).
    std::uint64_t stateChecks() const;
    /// The inner space information (FCL validity, OMPL's default resolution).
    const ompl::base::SpaceInformationPtr& fclSpaceInformation() const { return fclSi_; }

private:
    class Validity;
    std::shared_ptr<const Scene> scene_;
    std::shared_ptr<const CollisionChecker> counter_;
    bool rotation_;
    ompl::base::SpaceInformationPtr fclSi_;
    std::shared_ptr<Validity> validity_;
    ompl::base::PlannerPtr inner_;
    ompl::base::ProblemDefinitionPtr innerPdef_;
};

}  // namespace unbolt::baselines
