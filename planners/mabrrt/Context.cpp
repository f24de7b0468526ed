#include "planners/mabrrt/Context.h"

#include <chrono>

namespace unbolt::planners::mabrrt {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

bool Context::checkMotion(const ompl::base::State* a, const ompl::base::State* b, std::size_t* count,
                          double* seconds) const {
    const auto t0 = Clock::now();
    ++counters_->motionChecks;
    ++counters_->stats.growthChecks;
    if (count != nullptr) ++*count;
    const bool ok = si_->checkMotion(a, b);
    const double s = since(t0);
    counters_->stats.motionSeconds += s;
    if (seconds != nullptr) *seconds += s;
    return ok;
}

bool Context::checkMotion(const ompl::base::State* a, const ompl::base::State* b,
                          std::pair<ompl::base::State*, double>& last, std::size_t* count, double* seconds) const {
    const auto t0 = Clock::now();
    ++counters_->motionChecks;
    ++counters_->stats.growthChecks;
    if (count != nullptr) ++*count;
    const bool ok = si_->checkMotion(a, b, last);
    const double s = since(t0);
    counters_->stats.motionSeconds += s;
    if (seconds != nullptr) *seconds += s;
    return ok;
}

bool Context::isValid(const ompl::base::State* s, std::size_t* count) const {
    ++counters_->stats.scanStates;
    if (count != nullptr) ++*count;
    return si_->isValid(s);
}

}  // namespace unbolt::planners::mabrrt
