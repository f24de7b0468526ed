#pragma once
// Re-anchoring (reanchor; an extension of MabRrt, Reanchoring.cpp), called by a connect arm blocked at once.
//
// Invariant: the anchor, the principal axis and the cylinders move only when a sphere batch at r* around the
// new anchor has valid samples ahead (their cosine with the incoming probe at least reanchor_backward_cos); those
// samples join the tree as children of the new anchor (checked motions) and are all the new PCA rests on.
#include <Eigen/Core>

#include "planners/mabrrt/Context.h"
#include "planners/mabrrt/Core.h"

namespace unbolt::planners::mabrrt {

class Reanchoring {
public:
    explicit Reanchoring(Core& core) : core_(core), p_(core.p) {}
    /// Re-anchors axis and cylinders at `node`, reached moving along `incoming`; false if no sample ahead is
    /// valid (the anchor is kept).
    bool at(const Context& ctx, Motion* node, const Eigen::VectorXd& incoming);

private:
    Core& core_;
    const ReanchorParams& p_;
};

}  // namespace unbolt::planners::mabrrt
