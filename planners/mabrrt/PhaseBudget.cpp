#include "planners/mabrrt/PhaseBudget.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <utility>

namespace unbolt::planners::mabrrt {

double steadySeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

PhaseBudget::PhaseBudget(const Limits& limits, Clock clock, CheckCount checks,
                         const ompl::base::PlannerTerminationCondition& outer)
    : limits_(limits), clock_(std::move(clock)), checks_(std::move(checks)), outer_(outer),
      stop_([this] { return outer_() || slotUsed(); }) {
    t0_ = clock_();
    c0_ = checks_();
}

double PhaseBudget::slotShare(std::size_t slotsLeft) {
    const double n = static_cast<double>(std::max<std::size_t>(slotsLeft, 1));
    return (n + 1.0) / (2.0 * n);
}

void PhaseBudget::beginSlot(std::size_t slotsLeft) {
    const double share = slotShare(slotsLeft);
    if (limits_.seconds > 0.0) {
        const double now = clock_();
        const double left = std::max(0.0, t0_ + limits_.seconds - now);
        slotEndSeconds_ = now + left * share;
        slotEndChecks_ = slotEnd(limits_.minChecks, slotsLeft);
    } else if (limits_.checks > 0) {
        slotEndChecks_ = slotEnd(limits_.checks, slotsLeft);
    }
    inSlot_ = true;
}

std::size_t PhaseBudget::slotEnd(std::size_t limit, std::size_t slotsLeft) const {
    const std::size_t now = checks_();
    const std::size_t end = c0_ + limit;
    const std::size_t left = end > now ? end - now : 0;
    return now + static_cast<std::size_t>(static_cast<double>(left) * slotShare(slotsLeft));
}

bool PhaseBudget::slotUsed() const {
    if (!inSlot_) return used();
    if (limits_.seconds > 0.0) return clock_() >= slotEndSeconds_ && checks_() >= slotEndChecks_;
    if (limits_.checks > 0) return checks_() >= slotEndChecks_;
    return false;
}

bool PhaseBudget::used() const {
    if (limits_.seconds > 0.0) return clock_() >= t0_ + limits_.seconds && checks_() >= c0_ + limits_.minChecks;
    if (limits_.checks > 0) return checks_() >= c0_ + limits_.checks;
    return false;
}

ompl::base::PlannerTerminationCondition PhaseBudget::stopAfterFirstPoll() const {
    auto polled = std::make_shared<bool>(false);
    return ompl::base::PlannerTerminationCondition([this, polled] {
        if (outer_()) return true;
        if (!*polled) {
            *polled = true;
            return false;
        }
        return slotUsed();
    });
}

void PhaseBudget::endSlot() {
    if (inSlot_ && limited() && slotUsed()) ++cut_;
    inSlot_ = false;
}

}  // namespace unbolt::planners::mabrrt
