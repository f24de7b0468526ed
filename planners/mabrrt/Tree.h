#pragma once
// The search tree of MabRrt: its motions in insertion order, the nearest-neighbour structure over them, the root
// (the first start), and the goal test that records the first motion reaching the goal. The core and every
// extension add to the tree through this object, never through the planner.
#include <cstddef>
#include <memory>
#include <vector>

#include <ompl/base/Goal.h>
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include "planners/mabrrt/Context.h"

namespace unbolt::planners::mabrrt {

/// A vertex of the tree: its state, its parent (null for a start) and its tag (PlannerData vertex tag).
struct Motion {
    ompl::base::State* state{nullptr};
    Motion* parent{nullptr};
    int tag{0};
};

/// Vertex tags: the arm that added the vertex (kUniform ... kRotate), or one of the kTag values.
enum ArmIndex : int {
    kUniform = 0,
    kPcPositive = 1,
    kPcNegative = 2,
    kConnectPositive = 3,
    kConnectNegative = 4,
    kRotate = 5  ///< the rotation-only arm (its vertices are tagged kTagRotate)
};
constexpr int kTagBurnIn = 5;  ///< scale-search sample (a child of the start)
constexpr int kTagStart = 6;
constexpr int kTagAxisProbe = 7;  ///< a probe's leg, a turn, a scan's pull or a screw step (phases, end probes)
constexpr int kTagReanchor = 8;   ///< sample of a re-anchoring batch (a child of the new anchor)
constexpr int kTagRotate = 9;     ///< added by the rotation arm

class Tree {
public:
    /// Goal tests are counted and timed in `counters` (goalTests, goalSeconds).
    Tree(ompl::base::SpaceInformationPtr si, Counters& counters);
    ~Tree();
    Tree(const Tree&) = delete;
    Tree& operator=(const Tree&) = delete;

    /// The nearest-neighbour structure OMPL's SelfConfig picks for `planner`, on the space's distance.
    void setup(const ompl::base::Planner* planner);
    /// Frees every motion: an empty tree, no root, no solution.
    void clear();
    /// The goal the motions are tested against (the problem's, set before each solve).
    void setGoal(const ompl::base::Goal* goal) { goal_ = goal; }

    /// A copy of `state` as a child of `parent` (null: a start; the first start is the root).
    Motion* add(const ompl::base::State* state, Motion* parent, int tag);
    /// True if the motion's state satisfies the goal (the first such motion is the solution).
    bool checkGoal(Motion* motion);
    bool solved() const { return goalMotion_ != nullptr; }
    Motion* solution() const { return goalMotion_; }
    Motion* root() const { return root_; }
    Motion* nearest(Motion* query) const { return nn_->nearest(query); }
    const std::vector<Motion*>& motions() const { return motions_; }
    std::size_t size() const { return motions_.size(); }

private:
    ompl::base::SpaceInformationPtr si_;
    Counters* counters_;
    const ompl::base::Goal* goal_{nullptr};
    std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
    std::vector<Motion*> motions_;  // insertion order
    Motion* root_{nullptr};
    Motion* goalMotion_{nullptr};
};

}  // namespace unbolt::planners::mabrrt
