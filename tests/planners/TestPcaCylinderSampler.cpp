#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <ompl/util/RandomNumbers.h>

#include "AnalyticProblems.h"
#include "planners/PcaCylinderSampler.h"
#include "planners/ScaleSearch.h"

namespace test = unbolt::planners::test;
using unbolt::planners::PcaCylinderSampler;

namespace {

double angleDeg(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return std::acos(std::clamp(std::abs(a.dot(b)) / (a.norm() * b.norm()), -1.0, 1.0)) * 180.0 / M_PI;
}

// Kolmogorov-Smirnov statistic of samples against a CDF on [0, 1].
template <class Cdf>
double ksStatistic(std::vector<double> x, Cdf cdf) {
    std::sort(x.begin(), x.end());
    const double n = static_cast<double>(x.size());
    double d = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double f = cdf(x[i]);
        d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
    }
    return d;
}

}  // namespace

TEST(PcaCylinderSampler, BurnInAxisOfAStraightBoreIsTheBoreAxis) {
    for (std::uint_fast32_t seed : {21u, 22u, 23u, 24u, 25u}) {
        test::seed(seed);
        test::BoreSpec spec;
        auto bore = test::makeBore(spec);
        unbolt::planners::ScaleSearchParams p;
        p.r0 = 7.0;
        p.rmin = 7e-6;
        p.rmax = 175.0;
        p.minValidSamples = 64;  // MabRrt's default burn_in_min_samples
        unbolt::planners::ScaleSearch search(bore.si, p);
        const auto result = search.run(bore.pdef->getStartState(0));
        ASSERT_GE(result.validPoints.size(), 5u);
        PcaCylinderSampler pca(3);
        for (const auto& pt : result.validPoints) pca.addSample(pt);  // start is the origin
        pca.recompute();
        const Eigen::Vector3d bore_axis(0, 0, 1);
        EXPECT_LT(angleDeg(pca.axis(), bore_axis), 5.0) << "seed " << seed;
        EXPECT_GT(pca.axis().dot(bore_axis), 0.0) << "first axis points towards the valid samples (out of the bore)";
        EXPECT_LE(pca.radius(), 1.2 * spec.clearance);  // R from the lateral spread: about the clearance
        EXPECT_GT(pca.radius(), 0.3 * spec.clearance);
    }
}

TEST(PcaCylinderSampler, RecalibrationNeverFlipsTheSign) {
    test::seed(26);
    ompl::RNG rng;
    PcaCylinderSampler pca(3);
    const Eigen::Vector3d truth = Eigen::Vector3d(1, 2, -0.5).normalized();
    for (int i = 0; i < 20; ++i)
        pca.addSample(rng.uniformReal(0.5, 1.0) * truth +
                      0.01 * Eigen::Vector3d(rng.gaussian01(), rng.gaussian01(), rng.gaussian01()));
    pca.recompute();
    EXPECT_GT(pca.axis().dot(truth), 0.99);
    Eigen::VectorXd previous = pca.axis();
    // Feed samples mostly on the NEGATIVE side: the eigenvector's sign is arbitrary, the
    // planner's must not change.
    for (int i = 0; i < 400; ++i) {
        const double h = rng.uniformReal(-3.0, 0.5);
        pca.addSample(h * truth + 0.05 * Eigen::Vector3d(rng.gaussian01(), rng.gaussian01(), rng.gaussian01()));
        pca.recompute();
        EXPECT_GE(pca.axis().dot(previous), 0.0) << "flip at sample " << i;
        previous = pca.axis();
    }
    EXPECT_GT(pca.axis().dot(truth), 0.99);
    EXPECT_NEAR(pca.axis().norm(), 1.0, 1e-12);
}

TEST(PcaCylinderSampler, SamplesStayInsideTheCylinder) {
    test::seed(27);
    for (unsigned int dim : {2u, 3u, 4u}) {
        PcaCylinderSampler pca(dim);
        Eigen::VectorXd axis = Eigen::VectorXd::Ones(dim).normalized();
        for (int i = 0; i < 50; ++i) {
            Eigen::VectorXd o = (1.0 + 0.01 * i) * axis;
            o[0] += (i % 2 ? 0.2 : -0.2);  // lateral spread
            pca.addSample(o);
        }
        pca.recompute();
        const double R = pca.radius();
        ASSERT_GT(R, 0.0);
        for (int dir : {+1, -1}) {
            for (int i = 0; i < 2000; ++i) {
                double h = 0.0;
                const Eigen::VectorXd s = pca.sample(dir, 2.0, 3.0, &h);
                const double along = s.dot(pca.axis());
                EXPECT_NEAR(along, dir * h, 1e-9);
                EXPECT_GE(h, 2.0);
                EXPECT_LE(h, 3.0);
                EXPECT_LE((s - along * pca.axis()).norm(), R * (1 + 1e-12));
            }
        }
    }
}

TEST(PcaCylinderSampler, RadialDistributionIsVolumeCorrect) {
    // The radial offset in the (N-1)-ball must have CDF rho^(N-1) (rho = r / R).
    // KS critical value at 1 % for n samples: 1.628 / sqrt(n).
    for (unsigned int dim : {2u, 3u}) {
        test::seed(28 + dim);
        PcaCylinderSampler pca(dim);
        pca.setRadiusQuantile(1.0);
        Eigen::VectorXd e = Eigen::VectorXd::Unit(dim, dim - 1);
        Eigen::VectorXd side = Eigen::VectorXd::Unit(dim, 0);
        pca.addSample(2.0 * e);
        pca.addSample(2.5 * e + 0.5 * side);
        pca.addSample(3.0 * e);
        pca.recompute();
        const double R = pca.radius();
        const int n = 4000;
        std::vector<double> rho, height;
        for (int i = 0; i < n; ++i) {
            double h = 0.0;
            const Eigen::VectorXd s = pca.sample(+1, 1.0, 2.0, &h);
            const double along = s.dot(pca.axis());
            rho.push_back((s - along * pca.axis()).norm() / R);
            height.push_back(along - 1.0);
        }
        const double crit = 1.628 / std::sqrt(static_cast<double>(n));
        const double k = static_cast<double>(dim - 1);
        EXPECT_LT(ksStatistic(rho, [k](double x) { return std::pow(x, k); }), crit) << "dim " << dim;
        EXPECT_LT(ksStatistic(height, [](double x) { return x; }), crit) << "dim " << dim;
        // And it is NOT the naive (uniform-in-rho) law in 3-D.
        if (dim == 3) {
            EXPECT_GT(ksStatistic(rho, [](double x) { return x; }), crit);
        }
    }
}

TEST(PcaCylinderSampler, RadiusFollowsQuantileAndFloor) {
    PcaCylinderSampler pca(3);
    for (int i = 1; i <= 10; ++i) {  // symmetric about the z axis, orthogonal distances 0.01 .. 0.1, twice
        pca.addSample(Eigen::Vector3d(0.01 * i, 0.0, 10.0));
        pca.addSample(Eigen::Vector3d(-0.01 * i, 0.0, 10.0));
    }
    pca.setRadiusQuantile(1.0);
    pca.recompute();
    EXPECT_NEAR(pca.radius(), 0.1, 1e-3);
    pca.setRadiusQuantile(0.5);
    pca.recompute();
    EXPECT_NEAR(pca.radius(), 0.05, 1e-3);
    pca.setRadiusFloor(0.2);
    pca.recompute();
    EXPECT_DOUBLE_EQ(pca.radius(), 0.2);
}

TEST(PcaCylinderSampler, IsotropicHalfSphereUsesTheMeanDirection) {
    // A peg resting on a blind bore's bottom: every direction of the upper half-sphere is
    // valid; its second moment about the start is isotropic, its mean points out.
    test::seed(29);
    ompl::RNG rng;
    PcaCylinderSampler pca(3);
    for (int i = 0; i < 64; ++i) {
        Eigen::Vector3d d(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
        d.normalize();
        d[2] = std::abs(d[2]);
        pca.addSample(0.04 * d);
    }
    pca.recompute();
    EXPECT_TRUE(pca.usedMeanDirection());
    EXPECT_LT(angleDeg(pca.axis(), Eigen::Vector3d::UnitZ()), 15.0);
    EXPECT_GT(pca.axis()[2], 0.0);
    pca.setIsotropyRatio(1.0);  // plain PCA: no reliable direction
    pca.recompute();
    EXPECT_FALSE(pca.usedMeanDirection());
}

TEST(PcaCylinderSampler, OrthonormalComplement) {
    const Eigen::VectorXd a = Eigen::Vector4d(0.3, -0.2, 0.9, 0.1).normalized();
    const Eigen::MatrixXd q = PcaCylinderSampler::orthonormalComplement(a);
    ASSERT_EQ(q.rows(), 4);
    ASSERT_EQ(q.cols(), 3);
    EXPECT_TRUE((q.transpose() * q).isApprox(Eigen::MatrixXd::Identity(3, 3), 1e-12));
    EXPECT_LT((q.transpose() * a).norm(), 1e-12);
}
