#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>

#include <ompl/util/RandomNumbers.h>

#include "AnalyticProblems.h"
#include "planners/SlidingWindowUcb.h"

namespace test = unbolt::planners::test;
using unbolt::planners::SlidingWindowUcb;

namespace {

// Naive O(W) reference: recompute counts and means from the last W pulls every time.
struct NaiveSwUcb {
    std::size_t arms, window;
    double beta;
    std::deque<std::pair<std::size_t, double>> history;

    std::size_t select() const {
        std::vector<double> n(arms, 0.0), sum(arms, 0.0);
        for (const auto& [arm, r] : history) {
            n[arm] += 1.0;
            sum[arm] += r;
        }
        const double total = static_cast<double>(history.size());
        std::size_t best = 0;
        double bestScore = -1e300;
        for (std::size_t b = 0; b < arms; ++b) {
            const double mean = n[b] > 0 ? sum[b] / n[b] : 0.0;
            const double s = mean + beta * std::sqrt(std::log(total + 1.0) / (n[b] + 1.0));
            if (s > bestScore) {
                bestScore = s;
                best = b;
            }
        }
        return best;
    }
    void update(std::size_t arm, double r) {
        history.emplace_back(arm, r);
        if (history.size() > window) history.pop_front();
    }
};

// Scripted, deterministic rewards (dyadic, so both implementations sum exactly):
// the best arm changes over time, with periodic droughts.
double scriptedReward(std::size_t arm, std::size_t t) {
    const std::size_t phase = (t / 300) % 3;
    if (arm == phase) return (t % 7 == 0) ? 0.0 : 0.75;
    return ((t + 3 * arm) % 4 == 0) ? 0.5 : 0.125;
}

}  // namespace

TEST(SlidingWindowUcb, MatchesAHandComputationOfTheFormula) {
    // First pulls worked by hand, 3 arms, beta = sqrt(2), W = 256:
    //  t=0: all scores sqrt(2) sqrt(ln 1 / 1) = 0 -> tie -> arm 0; reward 1.
    //  t=1: arm0 = 1 + sqrt(2) sqrt(ln2/2) = 1.8326, arms 1,2 = sqrt(2) sqrt(ln 2) = 1.1774 -> arm 0; reward 0.
    //  t=2: arm0 = 0.5 + sqrt(2) sqrt(ln3/3) = 1.3558, arms 1,2 = sqrt(2 ln 3) = 1.4823 -> arm 1.
    SlidingWindowUcb ucb(3);
    EXPECT_EQ(ucb.select(), 0u);
    ucb.update(0, 1.0);
    EXPECT_NEAR(ucb.score(0), 1.0 + std::sqrt(2.0) * std::sqrt(std::log(2.0) / 2.0), 1e-12);
    EXPECT_NEAR(ucb.score(1), std::sqrt(2.0 * std::log(2.0)), 1e-12);
    EXPECT_EQ(ucb.select(), 0u);
    ucb.update(0, 0.0);
    EXPECT_NEAR(ucb.score(0), 0.5 + std::sqrt(2.0) * std::sqrt(std::log(3.0) / 3.0), 1e-12);
    EXPECT_EQ(ucb.select(), 1u);
    EXPECT_DOUBLE_EQ(ucb.mean(2), 0.0);  // never pulled: mean 0
}

TEST(SlidingWindowUcb, ScriptedSequenceEqualsNaiveReference) {
    for (std::size_t window : {1u, 7u, 16u, 256u}) {
        for (std::size_t arms : {1u, 3u, 5u}) {
            SlidingWindowUcb ucb(arms, window, std::sqrt(2.0));
            NaiveSwUcb ref{arms, window, std::sqrt(2.0), {}};
            for (std::size_t t = 0; t < 3000; ++t) {
                const std::size_t a = ucb.select();
                ASSERT_EQ(a, ref.select()) << "window " << window << " arms " << arms << " t " << t;
                const double r = scriptedReward(a, t);
                ucb.update(a, r);
                ref.update(a, r);
                ASSERT_EQ(ucb.pullsInWindow(), ref.history.size());
            }
            EXPECT_EQ(ucb.totalPulls(), 3000u);
        }
    }
}

TEST(SlidingWindowUcb, ArmThatStopsPayingIsAbandonedWithinTheWindow) {
    const std::size_t W = 256;
    SlidingWindowUcb ucb(3, W);
    std::vector<std::size_t> pulls;
    const std::size_t stop = 2000;
    for (std::size_t t = 0; t < stop + 2 * W; ++t) {
        const std::size_t a = ucb.select();
        pulls.push_back(a);
        double r = 0.5;  // arms 1, 2 pay 0.5
        if (a == 0) r = t < stop ? 1.0 : 0.0;
        ucb.update(a, r);
    }
    auto share = [&](std::size_t from, std::size_t to) {
        std::size_t c = 0;
        for (std::size_t t = from; t < to; ++t) c += pulls[t] == 0;
        return static_cast<double>(c) / static_cast<double>(to - from);
    };
    EXPECT_GT(share(stop - W, stop), 0.7);        // dominant while it pays
    EXPECT_LT(share(stop + W, stop + 2 * W), 0.15);  // abandoned one window later
}

TEST(SlidingWindowUcb, EveryArmKeepsBeingPulled) {
    test::seed(31);
    ompl::RNG rng;
    const std::size_t W = 256;
    SlidingWindowUcb ucb(3, W);
    const double p[3] = {0.9, 0.5, 0.1};
    std::vector<std::size_t> last(3, 0), maxGap(3, 0);
    const std::size_t T = 50000;
    for (std::size_t t = 0; t < T; ++t) {
        const std::size_t a = ucb.select();
        maxGap[a] = std::max(maxGap[a], t - last[a]);
        last[a] = t;
        ucb.update(a, rng.uniform01() < p[a] ? 1.0 : 0.0);
    }
    for (std::size_t a = 0; a < 3; ++a) {
        maxGap[a] = std::max(maxGap[a], T - last[a]);
        EXPECT_LE(maxGap[a], 2 * W) << "arm " << a << " starved";
    }
}

TEST(SlidingWindowUcb, ResetForgetsAndScoresAreExposed) {
    SlidingWindowUcb ucb(4, 8, 1.0);
    for (int i = 0; i < 20; ++i) ucb.update(static_cast<std::size_t>(i % 4), 1.0);
    EXPECT_EQ(ucb.pullsInWindow(), 8u);
    EXPECT_EQ(ucb.count(0), 2u);
    EXPECT_EQ(ucb.scores().size(), 4u);
    ucb.reset();
    EXPECT_EQ(ucb.pullsInWindow(), 0u);
    EXPECT_EQ(ucb.totalPulls(), 0u);
    for (double s : ucb.scores()) EXPECT_DOUBLE_EQ(s, 0.0);
    EXPECT_THROW(ucb.update(4, 1.0), std::out_of_range);
    EXPECT_THROW(SlidingWindowUcb(0, 8, 1.0), std::invalid_argument);
}
