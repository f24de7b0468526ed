#pragma once
// A phase of MabRrt: an extension that runs once after clear(), before or after the scale search (Alg. 1), in the
// order of the planner's list (MabRrtExtensions.cpp); mabrrt-paper's list has none.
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
    /// Forgets what the phase learnt (MabRrt::clear()).
    virtual void clear() {}
};

}  // namespace unbolt::planners::mabrrt
