#pragma once
// What every part of MabRrt's solve() works through: the counted and timed motion and state checks, the view
// the displacements are read and written in, and the termination condition. Passed explicitly; a callee that
// needs another view gets a copy with it (withView), so no shared member changes what a callee sees.
#include <cstddef>
#include <utility>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "planners/TranslationView.h"
#include "planners/mabrrt/PhaseBudget.h"
#include "planners/mabrrt/Stats.h"

namespace unbolt::planners::mabrrt {

/// The checks made since clear(): every motion check of the planner, and where the time went.
struct Counters {
    std::size_t motionChecks{0};  ///< checkMotion calls (scale search included)
    Stats stats;
};

class Context {
public:
    Context(const ompl::base::SpaceInformation& si, Counters& counters, const DisplacementView& view,
            const ompl::base::PlannerTerminationCondition& ptc)
        : si_(&si), counters_(&counters), view_(&view), ptc_(&ptc), run_(&ptc) {}

    /// The same checks and termination condition, displacements read and written in `view`.
    Context withView(const DisplacementView& view) const {
        Context c(*this);
        c.view_ = &view;
        return c;
    }
    /// The same, stopping also at the end of the budget's current slot (a phase's share, PhaseBudget.h);
    /// runStopped() still asks the run's own condition.
    Context withBudget(const PhaseBudget& budget) const {
        Context c(*this);
        c.ptc_ = &budget.stop();
        c.budget_ = &budget;
        return c;
    }
    /// What a scale search polls: stop(), except that with a budget its first poll ignores the slot's end (a
    /// search cut by its share still draws one batch).
    ompl::base::PlannerTerminationCondition searchStop() const {
        return budget_ != nullptr ? budget_->stopAfterFirstPoll() : *ptc_;
    }
    const DisplacementView& view() const { return *view_; }
    const ompl::base::PlannerTerminationCondition& ptc() const { return *ptc_; }
    /// The termination condition holds: stop.
    bool stop() const { return (*ptc_)(); }
    /// The run's termination condition holds (the one solve() was given, not a phase's share).
    bool runStopped() const { return (*run_)(); }
    const ompl::base::SpaceInformation& si() const { return *si_; }
    Counters& counters() const { return *counters_; }
    Stats& stats() const { return counters_->stats; }

    /// A motion check of the growth (counted in motionChecks and growthChecks, timed in motionSeconds); `count`
    /// and `seconds` (optional) also receive it.
    bool checkMotion(const ompl::base::State* a, const ompl::base::State* b, std::size_t* count = nullptr,
                     double* seconds = nullptr) const;
    /// The same, with the last valid state and its fraction of the motion when blocked (OMPL's checkMotion).
    bool checkMotion(const ompl::base::State* a, const ompl::base::State* b,
                     std::pair<ompl::base::State*, double>& last, std::size_t* count = nullptr,
                     double* seconds = nullptr) const;
    /// A single-state validity test (counted in scanStates; `count` optional).
    bool isValid(const ompl::base::State* s, std::size_t* count = nullptr) const;

private:
    const ompl::base::SpaceInformation* si_;
    Counters* counters_;
    const DisplacementView* view_;
    const ompl::base::PlannerTerminationCondition* ptc_;
    const ompl::base::PlannerTerminationCondition* run_;
    const PhaseBudget* budget_{nullptr};
};

}  // namespace unbolt::planners::mabrrt
