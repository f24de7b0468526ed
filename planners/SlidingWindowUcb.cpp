#include "planners/SlidingWindowUcb.h"

#include <algorithm>
#include <stdexcept>

namespace unbolt::planners {

SlidingWindowUcb::SlidingWindowUcb(std::size_t arms, std::size_t window, double beta) : beta_(beta) {
    configure(arms, window, beta);
}

void SlidingWindowUcb::configure(std::size_t arms, std::size_t window, double beta) {
    if (arms == 0) throw std::invalid_argument("SlidingWindowUcb: need at least one arm");
    if (window == 0) throw std::invalid_argument("SlidingWindowUcb: window must be positive");
    ring_.assign(window, Pull{});
    counts_.assign(arms, 0);
    sums_.assign(arms, 0.0);
    beta_ = beta;
    reset();
}

void SlidingWindowUcb::reset() {
    std::fill(counts_.begin(), counts_.end(), 0);
    std::fill(sums_.begin(), sums_.end(), 0.0);
    head_ = 0;
    filled_ = 0;
    total_ = 0;
}

double SlidingWindowUcb::mean(std::size_t arm) const {
    const std::size_t n = counts_.at(arm);
    return n == 0 ? 0.0 : sums_[arm] / static_cast<double>(n);
}

double SlidingWindowUcb::score(std::size_t arm) const {
    const double n = static_cast<double>(counts_.at(arm));
    const double total = static_cast<double>(filled_);
    return mean(arm) + beta_ * std::sqrt(std::log(total + 1.0) / (n + 1.0));
}

std::vector<double> SlidingWindowUcb::scores() const {
    std::vector<double> out(counts_.size());
    for (std::size_t b = 0; b < counts_.size(); ++b) out[b] = score(b);
    return out;
}

std::size_t SlidingWindowUcb::select() const {
    std::size_t best = 0;
    double bestScore = score(0);
    for (std::size_t b = 1; b < counts_.size(); ++b) {
        const double s = score(b);
        if (s > bestScore) {  // strict: ties keep the lowest index
            best = b;
            bestScore = s;
        }
    }
    return best;
}

void SlidingWindowUcb::update(std::size_t arm, double reward) {
    if (arm >= counts_.size()) throw std::out_of_range("SlidingWindowUcb::update: no such arm");
    if (filled_ == ring_.size()) {  // evict the oldest pull, which sits where we write
        const Pull& old = ring_[head_];
        --counts_[old.arm];
        sums_[old.arm] -= old.reward;
        if (counts_[old.arm] == 0) sums_[old.arm] = 0.0;
    } else {
        ++filled_;
    }
    ring_[head_] = Pull{arm, reward};
    ++counts_[arm];
    sums_[arm] += reward;
    head_ = (head_ + 1) % ring_.size();
    ++total_;
    if (total_ % ring_.size() == 0) resum();
}

void SlidingWindowUcb::resum() {
    std::fill(sums_.begin(), sums_.end(), 0.0);
    // The window holds the last `filled_` pulls, ending just before head_.
    for (std::size_t i = 0; i < filled_; ++i) {
        const std::size_t slot = (head_ + ring_.size() - filled_ + i) % ring_.size();
        sums_[ring_[slot].arm] += ring_[slot].reward;
    }
}

}  // namespace unbolt::planners
