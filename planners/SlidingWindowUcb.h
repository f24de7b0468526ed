#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace unbolt::planners {

/// Sliding-window UCB (Garivier & Moulines 2008) as written in the paper:
///   arm = argmax_b  mean_b + beta * sqrt( ln(sum_c n_c + 1) / (n_b + 1) )
/// where n_b and mean_b count only the last `window` pulls. Ties go to the lowest index.
/// An arm not pulled inside the window has n_b = 0 and mean 0 (its score is the bare
/// exploration term). Updates are O(1): ring buffer plus per-arm running sums/counts; the
/// sums are recomputed exactly from the buffer once per `window` updates to stop drift.
class SlidingWindowUcb {
public:
    static constexpr std::size_t kDefaultWindow = 256;
    static constexpr double kDefaultBeta = 1.4142135623730951;  // sqrt(2)

    explicit SlidingWindowUcb(std::size_t arms = 3, std::size_t window = kDefaultWindow, double beta = kDefaultBeta);

    std::size_t arms() const { return counts_.size(); }
    std::size_t window() const { return ring_.size(); }
    double beta() const { return beta_; }

    /// Forgets every pull (keeps arms, window, beta).
    void reset();
    /// Changes the configuration and forgets every pull.
    void configure(std::size_t arms, std::size_t window, double beta);

    /// The arm to pull next.
    std::size_t select() const;
    /// Records the reward of one pull of `arm`.
    void update(std::size_t arm, double reward);

    double score(std::size_t arm) const;
    std::vector<double> scores() const;
    double mean(std::size_t arm) const;
    std::size_t count(std::size_t arm) const { return counts_.at(arm); }
    /// Pulls inside the window (sum_c n_c).
    std::size_t pullsInWindow() const { return filled_; }
    /// All pulls since the last reset.
    std::size_t totalPulls() const { return total_; }

private:
    struct Pull {
        std::size_t arm{0};
        double reward{0.0};
    };
    void resum();

    std::vector<Pull> ring_;
    std::vector<std::size_t> counts_;
    std::vector<double> sums_;
    std::size_t head_{0};    // next slot to write
    std::size_t filled_{0};  // pulls currently in the window
    std::size_t total_{0};
    double beta_;
};

}  // namespace unbolt::planners
