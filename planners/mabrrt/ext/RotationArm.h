#pragma once
// The rotation arm (SE(3), rotation_arm; an extension of MabRrt, RotationArm.cpp).
//
// Invariant: a pull turns a random tree node by a rotation vector uniform in the ball of radius w* (the
// translation kept); the turned state joins the tree only if it is in bounds and the turn is a free motion,
// and then it also teaches the screw axis (a PCA sample, as a valid cylinder sample does).
#include "planners/mabrrt/Arm.h"
#include "planners/mabrrt/Core.h"

namespace unbolt::planners::mabrrt {

class RotationArm : public Arm {
public:
    explicit RotationArm(Core& core) : core_(core) {}
    const char* name() const override { return "rotation"; }
    double pull(const Context& ctx, ompl::base::State* sample, ompl::base::State* scratch, bool* valid) override;

private:
    Core& core_;
};

}  // namespace unbolt::planners::mabrrt
