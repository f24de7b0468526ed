#pragma once
// How MabRrt's extensions plug into the paper's core (Alg. 1-3): a Phase runs once after clear(), before or
// after the scale search; an Arm is one more arm the bandit pulls. MabRrt keeps them in an explicit, ordered
// list built in setup() from the parameters (MabRrtExtensions.cpp); mabrrt-paper's list is empty.
#include <ompl/base/State.h>

#include "planners/mabrrt/Context.h"

namespace unbolt::planners::mabrrt {

class Phase {
public:
    enum class When { BeforeScaleSearch, AfterScaleSearch };
    virtual ~Phase() = default;
    virtual const char* name() const = 0;
    virtual When when() const = 0;
    /// Runs the phase (it obeys ctx's termination condition); true if it reached the goal: the phases after it
    /// do not run.
    virtual bool run(const Context& ctx) = 0;
};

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
    /// Forgets what the arm learnt (MabRrt::clear()).
    virtual void clear() {}
    /// One pull; `a` and `b` are scratch states. Sets *valid when the pull added to the tree; returns the reward.
    virtual double pull(const Context& ctx, ompl::base::State* a, ompl::base::State* b, bool* valid) = 0;
};

}  // namespace unbolt::planners::mabrrt
