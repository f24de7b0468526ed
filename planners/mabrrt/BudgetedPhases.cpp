// MabRrt's phases before the RRT loop in their shares of the phase budget (planners/mabrrt/PhaseBudget.h): the
// phases before Alg. 1, Alg. 1 (with the angular and joint searches in SE(3)), the phases after it, one slot each.
#include <ompl/base/MotionValidator.h>

#include "planners/MabRrt.h"

namespace unbolt::planners {

mabrrt::PhaseBudget::Limits MabRrt::phaseLimits() const {
    mabrrt::PhaseBudget::Limits limits;
    if (!(p_.phaseShare > 0.0)) return limits;  // no budget: only the run's termination condition
    if (p_.timeLimit > 0.0) {
        limits.seconds = p_.phaseShare * p_.timeLimit;
        limits.minChecks = p_.phaseMinChecks;
    } else
        limits.checks = p_.phaseChecks;
    return limits;
}

bool MabRrt::runPhasesInBudget(const Context& ctx) {
    using When = mabrrt::Phase::When;
    const auto checks = [this] {
        const auto& mv = si_->getMotionValidator();
        const std::size_t motions = mv ? mv->getValidMotionCount() + mv->getInvalidMotionCount() : counters_.motionChecks;
        return motions + counters_.stats.scanStates;
    };
    mabrrt::PhaseBudget budget(phaseLimits(), phaseClock_ ? phaseClock_ : mabrrt::PhaseBudget::Clock(mabrrt::steadySeconds),
                               checks, ctx.ptc());
    std::size_t slots = core_.initialised ? 0 : 1;
    for (const auto& phase : phases_)
        if (!(phase->when() == When::BeforeScaleSearch ? core_.ranBefore : core_.ranAfter)) ++slots;
    const std::size_t slotsBefore = slots;

    bool stopped = false;
    runPhases(ctx, When::BeforeScaleSearch, budget, slots);
    if (!core_.initialised && !core_.tree.solved()) {
        budget.beginSlot(slots > 0 ? slots-- : 1);
        stopped = !initialise(ctx.withBudget(budget));
        budget.endSlot();
    }
    if (!stopped && core_.initialised) runPhases(ctx, When::AfterScaleSearch, budget, slots);

    budgetStats_.limited = budget.limited();
    const auto limits = phaseLimits();
    budgetStats_.limitSeconds = limits.seconds;
    budgetStats_.limitChecks = limits.checks;
    budgetStats_.seconds += budget.secondsUsed();
    budgetStats_.checks += budget.checksUsed();
    budgetStats_.slots += slotsBefore - slots;
    budgetStats_.slotsCut += budget.slotsCut();
    if (budget.slotsCut() > 0)
        OMPL_INFORM("%s: phase budget: %zu of %zu phases cut by their share (%.3f s, %zu checks before the loop)",
                    getName().c_str(), budget.slotsCut(), slotsBefore - slots, budget.secondsUsed(), budget.checksUsed());
    return !stopped;
}

}  // namespace unbolt::planners
