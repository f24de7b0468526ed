#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "AnalyticProblems.h"
#include "planners/SphereSampler.h"

using unbolt::planners::SphereSampler;
namespace test = unbolt::planners::test;

TEST(SphereSampler, PointsLieOnTheSphereAroundTheCentre) {
    test::seed(11);
    for (unsigned int dim : {1u, 2u, 3u, 5u}) {
        SphereSampler sampler(dim);
        Eigen::VectorXd centre = Eigen::VectorXd::LinSpaced(dim, 1.0, 2.0);
        std::vector<Eigen::VectorXd> pts;
        sampler.sampleBatch(centre, 0.37, 64, pts);
        ASSERT_EQ(pts.size(), 64u);
        for (const auto& p : pts) EXPECT_NEAR((p - centre).norm(), 0.37, 1e-12) << "dim " << dim;
    }
}

TEST(SphereSampler, BatchCoversTheSphereEvenly) {
    // Octant counts of many 3-D batches, and arc counts in 2-D: each close to its share.
    test::seed(12);
    SphereSampler s3(3);
    std::vector<Eigen::VectorXd> pts;
    for (int i = 0; i < 100; ++i) s3.sampleBatch(Eigen::Vector3d::Zero(), 1.0, 64, pts);
    std::vector<int> octant(8, 0);
    for (const auto& p : pts) octant[(p[0] > 0) + 2 * (p[1] > 0) + 4 * (p[2] > 0)]++;
    for (int c : octant) EXPECT_NEAR(c, 6400 / 8, 6400 / 8 * 0.12);

    SphereSampler s2(2);
    pts.clear();
    for (int i = 0; i < 100; ++i) s2.sampleBatch(Eigen::Vector2d::Zero(), 1.0, 64, pts);
    std::vector<int> arc(8, 0);
    for (const auto& p : pts) {
        double a = std::atan2(p[1], p[0]) + M_PI;
        arc[std::min(7, static_cast<int>(a / (2 * M_PI) * 8))]++;
    }
    for (int c : arc) EXPECT_NEAR(c, 800, 800 * 0.12);
}

TEST(SphereSampler, LatticeHalfIsMoreEvenThanUniform) {
    // The lattice points alone (odd indices) must have lower discrepancy than uniform ones:
    // compare the largest empty gap between consecutive angles on the circle.
    test::seed(13);
    SphereSampler s(2);
    double latticeGap = 0.0;
    double uniformGap = 0.0;
    for (int rep = 0; rep < 20; ++rep) {
        std::vector<Eigen::VectorXd> pts;
        s.sampleBatch(Eigen::Vector2d::Zero(), 1.0, 64, pts);
        std::vector<double> lat, uni;
        for (std::size_t i = 0; i < pts.size(); ++i)
            (i % 2 ? lat : uni).push_back(std::atan2(pts[i][1], pts[i][0]));
        for (auto* v : {&lat, &uni}) {
            std::sort(v->begin(), v->end());
            double gap = v->front() + 2 * M_PI - v->back();
            for (std::size_t i = 1; i < v->size(); ++i) gap = std::max(gap, (*v)[i] - (*v)[i - 1]);
            (v == &lat ? latticeGap : uniformGap) += gap;
        }
    }
    EXPECT_LT(latticeGap, uniformGap);
}

TEST(SphereSampler, JitterMovesTheLatticeBetweenBatches) {
    test::seed(14);
    SphereSampler fixed(3, 0.0);
    EXPECT_TRUE(fixed.fibonacciDirection(5, 32).isApprox(fixed.fibonacciDirection(5, 32)));
    SphereSampler jittered(3);
    EXPECT_DOUBLE_EQ(jittered.fiboJitter(), M_PI / 8);
    const Eigen::VectorXd a = jittered.fibonacciDirection(5, 32);
    const Eigen::VectorXd b = jittered.fibonacciDirection(5, 32);
    EXPECT_FALSE(a.isApprox(b));
    // Jitter is bounded: the point stays near its unjittered lattice position.
    EXPECT_LT((a - fixed.fibonacciDirection(5, 32)).norm(), 0.5);
}

TEST(SphereSampler, SameSeedSameBatch) {
    std::vector<Eigen::VectorXd> first, second;
    test::seed(15);
    {
        SphereSampler s(3);
        s.sampleBatch(Eigen::Vector3d::Zero(), 2.0, 64, first);
    }
    test::seed(15);
    {
        SphereSampler s(3);
        s.sampleBatch(Eigen::Vector3d::Zero(), 2.0, 64, second);
    }
    ASSERT_EQ(first.size(), second.size());
    for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i], second[i]);
}
