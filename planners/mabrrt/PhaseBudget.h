#pragma once
// The share of a run the phases before the RRT loop may use (the extensions' phases and the scale search),
// so that none of them starves the loop. OMPL's termination condition says only "stop now", never how much
// time is left, so the budget is given: `time_limit` (the registry sets it from the run's time limit) times
// `phase_share`; without a time limit, `phase_checks` motion checks and state tests. The phases run in
// slots, one after the other. A slot may use what the slots before it left, except half an equal share for
// each slot after it: of n slots still to run (it included), (n + 1) / 2n of what is left. So no slot is cut
// while the phases together fit in the budget, and each later slot keeps at least half an equal share.
#include <cstddef>
#include <functional>

#include <ompl/base/PlannerTerminationCondition.h>

namespace unbolt::planners::mabrrt {

class PhaseBudget {
public:
    /// Seconds on a monotonic clock.
    using Clock = std::function<double()>;
    /// Checks made so far (motion checks and single-state tests).
    using CheckCount = std::function<std::size_t()>;
    /// The phases' budget: `seconds` > 0 on the clock (but never before `minChecks` checks), else `checks` > 0,
    /// else none (only `outer` stops them).
    struct Limits {
        double seconds{0.0};
        std::size_t checks{0};
        std::size_t minChecks{0};
    };

    PhaseBudget(const Limits& limits, Clock clock, CheckCount checks,
                const ompl::base::PlannerTerminationCondition& outer);
    PhaseBudget(const PhaseBudget&) = delete;
    PhaseBudget& operator=(const PhaseBudget&) = delete;

    /// True when a limit is set.
    bool limited() const { return limits_.seconds > 0.0 || limits_.checks > 0; }
    /// Begins the next slot, `slotsLeft` of them still to run with this one: its end is now plus slotShare() of
    /// what is left of the budget.
    void beginSlot(std::size_t slotsLeft);
    /// The share of what is left a slot may use, of `slotsLeft` still to run: (n + 1) / 2n (1 for the last).
    static double slotShare(std::size_t slotsLeft);
    /// The current slot's share is used.
    bool slotUsed() const;
    /// The whole budget is used.
    bool used() const;
    /// The run's termination condition holds (not only the slot's).
    bool outerStopped() const { return outer_(); }
    /// The run's termination condition or the slot's end: what a phase polls.
    const ompl::base::PlannerTerminationCondition& stop() const { return stop_; }
    /// The same, except that its first poll ignores the slot (a search cut by its slot still draws one batch,
    /// so that what follows it has a scale and samples).
    ompl::base::PlannerTerminationCondition stopAfterFirstPoll() const;

    /// Seconds and checks spent since the budget began.
    double secondsUsed() const { return clock_() - t0_; }
    std::size_t checksUsed() const { return checks_() - c0_; }
    /// Slots that ended because their share was used (counted by endSlot()).
    std::size_t slotsCut() const { return cut_; }
    /// Ends the current slot; counts it as cut when its share was used.
    void endSlot();

private:
    Limits limits_;
    Clock clock_;
    CheckCount checks_;
    ompl::base::PlannerTerminationCondition outer_;
    ompl::base::PlannerTerminationCondition stop_;
    double t0_{0.0};
    std::size_t c0_{0};
    /// The check count a slot of `slotsLeft` ends at, of a budget of `limit` checks.
    std::size_t slotEnd(std::size_t limit, std::size_t slotsLeft) const;
    double slotEndSeconds_{0.0};   // on the clock
    std::size_t slotEndChecks_{0}; // on the check count
    bool inSlot_{false};
    std::size_t cut_{0};
};

/// Where the phases before the RRT loop ended, as MabRrt::phaseBudgetStats() reports it.
struct PhaseBudgetStats {
    bool limited{false};      ///< a budget was set (time_limit x phase_share, or phase_checks)
    double limitSeconds{0.0}; ///< the budget in seconds (0: none, or in checks)
    std::size_t limitChecks{0};
    double seconds{0.0};      ///< on the budget's clock, from the start of the phases to the loop's
    std::size_t checks{0};    ///< motion checks and state tests in that time
    std::size_t slots{0};     ///< phases (and the scale search) run in the budget
    std::size_t slotsCut{0};  ///< of them, stopped because their share was used
};

/// The steady clock in seconds (PhaseBudget's default).
double steadySeconds();

}  // namespace unbolt::planners::mabrrt
