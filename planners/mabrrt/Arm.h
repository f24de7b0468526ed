#pragma once
// An arm of MabRrt's bandit beyond the paper's three (uniform, PC+, PC-): an extension the RRT loop pulls when
// the sliding-window UCB picks it, in the order of the planner's list (MabRrtExtensions.cpp).
#include <ompl/base/State.h>

#include "planners/mabrrt/Context.h"

namespace unbolt::planners::mabrrt {

class Arm {
public:
    virtual ~Arm() = default;
    virtual const char* name() const = 0;
    /// False: the arm is not pulled now (the bandit's best other arm is). May revive the arm.
    virtual bool available() { return true; }
    /// Pulled once before the bandit decides (UCB's first pulls), in the list's order.
    virtual bool pullFirst() const { return false; }
    /// Pulled at once, before the bandit and the first pulls (a local arm's first pull at a new anchor).
    virtual bool pullNow() const { return false; }
    /// Called after every iteration of the loop (a local arm watches the frontier).
    virtual void afterIteration(const Context&) {}
    /// Forgets what the arm learnt (MabRrt::clear()).
    virtual void clear() {}
    /// One pull; `a` and `b` are scratch states. Sets *valid when the pull added to the tree; returns the reward.
    virtual double pull(const Context& ctx, ompl::base::State* a, ompl::base::State* b, bool* valid) = 0;
};

}  // namespace unbolt::planners::mabrrt
