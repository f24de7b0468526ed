#pragma once
// MateVec-TRRT, the geometric baseline of Assemble-Them-All: straight probes along mating vectors,
// then a targetless RRT biased toward leaving the fixed parts' bounding box.
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

#include "core/Scene.h"

namespace unbolt::baselines {

/// Assemble-Them-All's mating vectors: the unit face normals of all parts (moving and fixed), duplicates
/// removed and sorted lexicographically (numpy's unique), then merged greedily: a normal is kept unless a
/// kept vector has cosine > `mergeCosine` with it. The probes try them in this order.
std::vector<Eigen::Vector3d> matingVectors(const Scene& scene, double mergeCosine = 0.95);

/// MateVec-TRRT as Assemble-Them-All defines it (baselines/run_joint_plan.py, pyplanners/targetless_rrt.py),
/// its absolute defaults scaled by L (ATA normalises scenes to L = 10):
///  1. Probes: from the start, walk along each mating vector up to probe_length x L in steps of
///     step x L; a step that collides ends that probe; the first step in the goal is the solution
///     (path: start, that state; it joins the tree as the start's child). ATA probes only without rotation; here an SE(3) probe moves the
///     translation and keeps the start rotation.
///  1b. Rotation probes (SE(3) only, "rotation_probes" 1, an addition to ATA for scenes that must turn): when
///     no straight probe succeeds, turn the part about each mating vector (axis through its rotation centre)
///     in steps of rotation_step radians up to probe_angle or the first colliding step (the motion validator
///     checks each step); every turned state joins the tree as a chain from the start and runs the straight
///     probes of 1 from there (path: start, the turns, the straight step in the goal). In R^3 nothing changes.
///  2. Targetless RRT: each iteration (the first always) with probability goal_bias picks, over all
///     tree nodes and the six axis directions, the node closest to moving its bounding box out of the
///     fixed parts' bounding box along one axis, and extends it straight to that exit; otherwise it
///     draws a collision-free uniform sample (rejection) and extends the nearest node toward it.
///     An extension goes all the way (no range) and adds a node every step x L up to the first
///     collision; every node is goal-tested. How far a probe or extension is collision-free is found by
///     one call of the problem's motion validator (lastValid), not one call per step: the same answer at
///     the validator's resolution, without re-checking each step's start pose. Probes and extensions are
///     clipped to the state bounds (a validator rejects a motion whose end is out of bounds).
/// Deviations (each a parameter): the exit target lies bbox_margin x L beyond the bounding-box face
/// (ATA: on it, where touching hulls make the goal test ambiguous); nearest neighbours from OMPL's
/// SelfConfig (ATA: linear scan, same answer); the per-direction closest node is kept incrementally
/// (ATA: a scan of all nodes, same answer). No approximate solutions (ATA returns none either).
///
/// Parameters (declareParam): "mating_cosine" 0.95, "probe_length" 2 (x L), "step" 1e-3 (x L),
/// "goal_bias" 0.2, "bbox_margin" 1e-3 (x L), "rotation_probes" 1, "rotation_step" pi/12, "probe_angle" pi.
class MateVecTrrt : public ompl::base::Planner {
public:
    /// `si`'s space must be the R^3 or SE(3) space of makeProblem() for this scene.
    MateVecTrrt(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene);
    ~MateVecTrrt() override;

    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    void setMatingCosine(double v) { matingCosine_ = v; }   ///< "mating_cosine", 0.95
    double getMatingCosine() const { return matingCosine_; }
    void setProbeLength(double v) { probeLength_ = v; }     ///< "probe_length", 2 (x L)
    double getProbeLength() const { return probeLength_; }
    void setStep(double v) { step_ = v; }                   ///< "step", 1e-3 (x L)
    double getStep() const { return step_; }
    void setGoalBias(double v) { goalBias_ = v; }           ///< "goal_bias", 0.2
    double getGoalBias() const { return goalBias_; }
    void setBboxMargin(double v) { bboxMargin_ = v; }       ///< "bbox_margin", 1e-3 (x L)
    double getBboxMargin() const { return bboxMargin_; }
    void setRotationProbes(bool v) { rotationProbes_ = v; }  ///< "rotation_probes", 1 (SE(3) only)
    bool getRotationProbes() const { return rotationProbes_; }
    void setRotationStep(double v) { rotationStep_ = v; }    ///< "rotation_step", pi/12 (radians)
    double getRotationStep() const { return rotationStep_; }
    void setProbeAngle(double v) { probeAngle_ = v; }        ///< "probe_angle", pi (radians)
    double getProbeAngle() const { return probeAngle_; }

    // --- diagnostics since clear() ---
    const std::vector<Eigen::Vector3d>& matingVectors() const { return matingVectors_; }
    /// True when the last solution came from a straight probe (no tree growth).
    bool solvedByProbe() const { return solvedByProbe_; }
    bool probesDone() const { return probesDone_; }
    /// Probe steps goal-tested and RRT iterations.
    std::size_t probeSteps() const { return probeSteps_; }
    /// Turn steps of the rotation probes (SE(3)).
    std::size_t rotationProbeSteps() const { return rotationProbeSteps_; }
    std::size_t iterations() const { return iterations_; }
    std::size_t treeSize() const { return motions_.size(); }

private:
    struct Motion {
        ompl::base::State* state{nullptr};
        Motion* parent{nullptr};
    };
    /// Distance the node's posed moving bounding box must travel along direction d (axis d / 2, towards
    /// -axis for even d) to leave the fixed parts' bounding box.
    struct Exit {
        Motion* motion{nullptr};
        double distance{0.0};
    };

    Motion* addMotion(const ompl::base::State* state, Motion* parent);
    /// The straight probes along every mating vector from `from` (its rotation kept): the goal node reached
    /// (a child of `from`), or null; `interrupted` set when the termination condition cut them short.
    Motion* translationProbes(Motion* from, const ompl::base::PlannerTerminationCondition& ptc, bool* interrupted);
    /// False when the termination condition cut the probes short (the next solve() runs them again).
    bool runProbes(const ompl::base::PlannerTerminationCondition& ptc, Motion* startMotion);
    /// Extends `from` toward `target`; returns the goal node reached, if any; `reached` = went all the way.
    Motion* extend(Motion* from, const ompl::base::State* target, const ompl::base::PlannerTerminationCondition& ptc,
                   bool* reached);
    bool isGoal(const ompl::base::State* state) const;
    /// Largest t in [0, 1] such that the translation from + t (to - from) is inside the state bounds.
    double boundsFraction(const ompl::base::State* from, const ompl::base::State* to) const;
    /// Collision-free fraction of the straight motion from -> to: one call of the problem's motion validator.
    double freeFraction(const ompl::base::State* from, const ompl::base::State* to) const;
    /// Largest displacement of any point of the moving part between two states (translation + angle x radius).
    double displacement(const ompl::base::State* a, const ompl::base::State* b) const;
    Eigen::Vector3d translationOf(const ompl::base::State* state) const;
    void setTranslation(ompl::base::State* state, const Eigen::Vector3d& t) const;
    Aabb movingBox(const ompl::base::State* state) const;
    /// Adds the tree path to goalMotion_ to the problem definition.
    void reportSolution();
    void freeMemory();

    std::shared_ptr<const Scene> scene_;
    double matingCosine_{0.95};
    double probeLength_{2.0};
    double step_{1e-3};
    double goalBias_{0.2};
    double bboxMargin_{1e-3};
    bool rotationProbes_{true};
    double rotationStep_{3.14159265358979323846 / 12.0};
    double probeAngle_{3.14159265358979323846};

    // derived at setup()
    bool rotation_{false};
    double scale_{1.0};
    double movingRadius_{0.0};
    Aabb fixedBox_;
    ompl::base::RealVectorBounds bounds_{3};  ///< translation bounds of the space
    Aabb movingBox0_;                      ///< moving part's box in assembled pose
    std::vector<Eigen::Vector3d> movingPoints_;  ///< its vertices (bounding boxes under rotation)
    Eigen::Vector3d center_{Eigen::Vector3d::Zero()};
    std::vector<Eigen::Vector3d> matingVectors_;

    // search state
    ompl::base::StateSamplerPtr sampler_;
    std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
    std::vector<Motion*> motions_;
    std::array<Exit, 6> exits_{};
    Motion* goalMotion_{nullptr};
    bool probesDone_{false};
    bool solvedByProbe_{false};
    std::size_t probeSteps_{0};
    std::size_t rotationProbeSteps_{0};
    std::size_t iterations_{0};
    ompl::RNG rng_;
};

}  // namespace unbolt::baselines
