#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "AnalyticProblems.h"
#include "planners/ScaleSearch.h"

namespace ob = ompl::base;
namespace test = unbolt::planners::test;
using unbolt::planners::ScaleSearch;
using unbolt::planners::ScaleSearchParams;
using unbolt::planners::ScaleSearchResult;

namespace {

ScaleSearchParams paperParams(double r0) {
    ScaleSearchParams p;  // the paper's values on L = 10 scenes
    p.r0 = r0;
    p.rmin = 1e-6;
    p.rmax = 25.0;
    return p;
}

ScaleSearchResult runFrom(const test::AnalyticProblem& problem, const ScaleSearchParams& p) {
    ScaleSearch search(problem.si, p);
    return search.run(problem.pdef->getStartState(0));
}

void expectConverged(const ScaleSearchResult& r, const ScaleSearchParams& p) {
    ASSERT_TRUE(r.converged);
    ASSERT_FALSE(r.history.empty());
    EXPECT_GE(r.history.back().validityRate, p.alphaMin);
    EXPECT_LE(r.history.back().validityRate, p.alphaMax);
    EXPECT_DOUBLE_EQ(r.history.back().radius, r.radius);
}

}  // namespace

TEST(ScaleSearch, TunnelConvergesFromBothSidesToTheSameScale) {
    // Tunnel of width 5. Analytic band (bars longer than 2 r): validity (2/pi) asin(2.5 / r)
    // in [0.1, 0.5] <=> r in [3.54, 16], itself a factor 4.5 wide. The probe at r0 = 25 has
    // true validity 0.064; with 64 samples it is accepted by noise in ~15 % of seeds (the
    // paper's Alg. 1 has no confirmation step), so the factor-3 agreement is asserted on
    // the medians and on the large majority of seeds, not on every single seed.
    const std::size_t seeds = 20;
    std::vector<double> fromSmall, fromLarge;
    std::size_t agree = 0;
    for (std::uint_fast32_t seed = 1; seed <= seeds; ++seed) {
        test::seed(seed);
        auto tunnel = test::makeTunnel(5.0);
        const auto small = runFrom(tunnel, paperParams(1e-6));
        const auto large = runFrom(tunnel, paperParams(25.0));
        expectConverged(small, paperParams(1e-6));
        expectConverged(large, paperParams(25.0));
        fromSmall.push_back(small.radius);
        fromLarge.push_back(large.radius);
        const double ratio = std::max(small.radius, large.radius) / std::min(small.radius, large.radius);
        agree += ratio < 3.0;
        EXPECT_GT(small.radius, 3.0);
        EXPECT_LT(small.radius, 17.0);
        EXPECT_GT(large.radius, 3.0);
        // From 1e-6 the radius only grows (everything is valid until the bars are hit).
        for (std::size_t i = 1; i < small.history.size(); ++i)
            EXPECT_NEAR(small.history[i].radius / small.history[i - 1].radius, std::exp(0.7), 1e-9);
        // From 25 every step that does not converge shrinks by e^0.9 first.
        if (large.history.size() >= 2) {
            EXPECT_NEAR(large.history[0].radius / large.history[1].radius, std::exp(0.9), 1e-9);
        }
        // Returned samples are valid.
        for (const auto& pt : large.validPoints) EXPECT_TRUE(test::tunnelFree(test::TunnelSpec{}, pt[0], pt[1]));
    }
    std::sort(fromSmall.begin(), fromSmall.end());
    std::sort(fromLarge.begin(), fromLarge.end());
    const double medianRatio = fromLarge[seeds / 2] / fromSmall[seeds / 2];
    EXPECT_LT(std::max(medianRatio, 1.0 / medianRatio), 3.0);
    EXPECT_GE(agree, seeds * 7 / 10) << "seeds whose two radii agree within a factor 3";
}

TEST(ScaleSearch, BoreConvergesToTheClearanceScale) {
    test::seed(4);
    test::BoreSpec spec;
    auto bore = test::makeBore(spec);
    ScaleSearchParams p = paperParams(7.0);  // 0.1 L with L = 70
    p.rmin = 7e-6;
    p.rmax = 175.0;
    p.minValidSamples = 64;
    const auto r = runFrom(bore, p);
    expectConverged(r, p);
    EXPECT_GE(r.validPoints.size(), 64u);  // extra batches at r*
    // Valid share of the sphere: 1/2 for r <= c, cap (1 - cos) / 2 beyond: [0.1, 0.5] <=> r in [c, c / 0.6].
    EXPECT_GT(r.radius, 0.7 * spec.clearance);
    EXPECT_LT(r.radius, 1.4 * spec.clearance / 0.6);
    ASSERT_FALSE(r.validPoints.empty());
    for (const auto& pt : r.validPoints) EXPECT_TRUE(test::boreFree(spec, pt[0], pt[1], pt[2]));
    EXPECT_GT(r.motionChecks, 0u);
}

TEST(ScaleSearch, FreeSpacePinsAtRmaxAndKeepsSamples) {
    test::seed(5);
    auto box = test::makeFreeBox(3);
    ScaleSearchParams p = paperParams(1.0);
    p.rmax = 4.0;  // inside the [-10, 10]^3 bounds: every sample valid
    const auto r = runFrom(box, p);
    EXPECT_FALSE(r.converged);
    EXPECT_DOUBLE_EQ(r.radius, 4.0);
    EXPECT_LT(r.history.size(), static_cast<std::size_t>(p.maxSteps));  // stopped once pinned
    EXPECT_EQ(r.validPoints.size(), p.batchSize);  // the last batch
}

TEST(ScaleSearch, BlockedStartShrinksToRmin) {
    test::seed(6);
    test::BoreSpec spec;
    spec.clearance = 1e-5;  // almost no lateral play: at r >= rmin = 1e-3 nearly every sample collides
    spec.stepFraction = 1e3;  // 0.01 checking step: endpoints decide here
    auto bore = test::makeBore(spec);
    ScaleSearchParams p = paperParams(1.0);
    p.rmin = 1e-3;
    const auto r = runFrom(bore, p);
    EXPECT_FALSE(r.converged);
    EXPECT_DOUBLE_EQ(r.radius, 1e-3);
    EXPECT_LT(r.history.size(), static_cast<std::size_t>(p.maxSteps));  // stopped once pinned at rmin
    for (const auto& step : r.history) EXPECT_LT(step.validityRate, p.alphaMin);
}

TEST(ScaleSearch, HonoursTheTerminationCondition) {
    test::seed(7);
    auto tunnel = test::makeTunnel(5.0);
    ScaleSearch search(tunnel.si, paperParams(1e-6));
    const ob::PlannerTerminationCondition stop([] { return true; });
    const auto r = search.run(tunnel.pdef->getStartState(0), &stop);
    EXPECT_TRUE(r.interrupted);
    EXPECT_TRUE(r.history.empty());
}

TEST(ScaleSearch, RejectsFactorsThatCannotMoveBothWays) {
    auto tunnel = test::makeTunnel(5.0);
    ScaleSearchParams p = paperParams(1.0);
    p.growth = std::exp(-0.7);  // the paper table's typo
    EXPECT_THROW(ScaleSearch(tunnel.si, p), std::invalid_argument);
}
