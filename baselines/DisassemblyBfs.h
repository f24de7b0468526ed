#pragma once
// Assemble-Them-All's disassembly BFS (physics baseline): breadth-first search over axis-aligned pushes.
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "core/Problem.h"
#include "baselines/PhysicsPlanner.h"
#include "sim/SimWorld.h"

namespace unbolt::baselines {

/// From each frontier state, push the part along each of the 6 axis actions (+-x, +-y, +-z forces; in SE(3) also
/// the 6 +-x, +-y, +-z torques: 12) frame after frame (frame skip 100 at dt 1e-3, each frame from rest) until it
/// stops making progress: the frame ends within "similarity" (5e-3 L) translation and "quat_similarity" (0.5,
/// min(|q1 - q2|, |q1 + q2|)) of an earlier frame end of the same push, or it leaves the bounds, or a simulated
/// pose is invalid, or "max_frames" pass. A push ending in the goal solves; otherwise its end state joins the next
/// stage unless it is similar to a state already found. Stages are breadth-first; in SE(3) each stage is sorted by
/// path length. The solution is the chain of simulated poses. Exhausting the search without reaching the goal
/// returns an approximate solution (closest state) or ABORT; a simulation that blows up returns CRASH.
///
/// Parameters (declareParam): "push_fraction" (0.05 L of free travel per frame), "frame_skip" (100), "dt" (1e-3),
/// "similarity" (5e-3, fraction of L), "quat_similarity" (0.5), "max_frames" (200 per push).
class DisassemblyBfs : public PhysicsPlanner {
public:
    DisassemblyBfs(const ompl::base::SpaceInformationPtr& si, const ExtractionProblem& problem);
    ~DisassemblyBfs() override;

    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    void setSimilarity(double v) { similarity_ = v; }
    double getSimilarity() const { return similarity_; }
    void setQuatSimilarity(double v) { quatSimilarity_ = v; }
    double getQuatSimilarity() const { return quatSimilarity_; }
    void setMaxFrames(int v) { maxFrames_ = v; }
    int getMaxFrames() const { return maxFrames_; }

    std::size_t pushes() const { return pushes_; }
    std::size_t stages() const { return stages_; }
    std::size_t nodeCount() const { return nodes_.size(); }
    bool exhausted() const { return exhausted_; }

    struct Node;

private:
    bool similar(const Pose& a, const Pose& b) const;
    void freeMemory();
    std::vector<Node*> nodes_;
    double similarity_ = 5e-3;
    double quatSimilarity_ = 0.5;
    int maxFrames_ = 200;
    std::size_t pushes_ = 0, stages_ = 0;
    bool exhausted_ = false;
};

}  // namespace unbolt::baselines
