// The valid-state-sampler RRT baselines: each OMPL sampler really changes where samples land, and the
// planners draw from them.
#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "assets/Environments2D.h"
#include "registry/PlannerRegistry.h"
#include "baselines/SamplerRrt.h"

using namespace unbolt;
using namespace unbolt::baselines;
namespace ob = ompl::base;

namespace {

// [-50, 50]^2 crossed by a 10 thick wall (y in [-5, 5]) with a 2 wide gap at x in [-1, 1].
// Free area: two 100 x 45 halves and the 2 x 10 gap (0.2 % of the free area).
std::shared_ptr<assets::Environment2D> gapWorld() {
    auto env = std::make_shared<assets::Environment2D>();
    env->title = "narrow-gap";
    env->obstacles.push_back(assets::rectangle({-50, -5}, {-1, 5}));
    env->obstacles.push_back(assets::rectangle({1, -5}, {50, 5}));
    env->start = {0, -30};
    env->goal = {0, 30};
    return env;
}

double distanceToSegment(const assets::Vec2& p, const assets::Vec2& a, const assets::Vec2& b) {
    const assets::Vec2 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (p - (a + t * ab)).norm();
}

// Distance of a free point to the nearest obstacle boundary.
double distanceToObstacles(const assets::Environment2D& env, const assets::Vec2& p) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& poly : env.obstacles)
        for (std::size_t i = 0; i < poly.size(); ++i)
            d = std::min(d, distanceToSegment(p, poly[i], poly[(i + 1) % poly.size()]));
    return d;
}

bool inGap(const assets::Vec2& p) { return std::abs(p.x()) <= 1.0 && std::abs(p.y()) <= 5.0; }

struct Draws {
    std::vector<assets::Vec2> points;
    std::size_t calls = 0;
};

// Calls sample() until `wanted` valid samples (or `maxCalls` calls).
Draws draw(ob::ValidStateSampler& sampler, const ob::SpaceInformationPtr& si, std::size_t wanted,
           std::size_t maxCalls) {
    Draws out;
    ob::State* s = si->allocState();
    while (out.points.size() < wanted && out.calls < maxCalls) {
        ++out.calls;
        if (!sampler.sample(s)) continue;
        const auto* rv = s->as<ob::RealVectorStateSpace::StateType>();
        EXPECT_TRUE(si->isValid(s));
        out.points.emplace_back(rv->values[0], rv->values[1]);
    }
    si->freeState(s);
    return out;
}

template <class Pred>
double fraction(const std::vector<assets::Vec2>& pts, Pred pred) {
    if (pts.empty()) return 0.0;
    return static_cast<double>(std::count_if(pts.begin(), pts.end(), pred)) / static_cast<double>(pts.size());
}

class SamplerDistribution : public ::testing::Test {
protected:
    void SetUp() override {
        ompl::RNG::setSeed(5);
        env = gapWorld();
        problem = assets::makeProblem2D(*env);
        ob::UniformValidStateSampler uniformSampler(problem.si.get());
        uniform = draw(uniformSampler, problem.si, 4000, 100000).points;
        ASSERT_EQ(uniform.size(), 4000u);
    }
    std::shared_ptr<assets::Environment2D> env;
    assets::Problem2D problem;
    std::vector<assets::Vec2> uniform;
};

}  // namespace

TEST_F(SamplerDistribution, BridgeSamplesLandInTheNarrowGap) {
    auto sampler = allocValidSampler(problem.si.get(), ValidSamplerKind::Bridge);
    const Draws bridge = draw(*sampler, problem.si, 300, 30000);
    ASSERT_GE(bridge.points.size(), 100u) << "bridge sampler succeeded " << bridge.points.size() << " of "
                                           << bridge.calls << " calls";
    const double fBridge = fraction(bridge.points, inGap);
    const double fUniform = fraction(uniform, inGap);
    RecordProperty("bridge_in_gap", std::to_string(fBridge));
    RecordProperty("uniform_in_gap", std::to_string(fUniform));
    EXPECT_GT(fBridge, 0.9);
    EXPECT_LT(fUniform, 0.02);
    EXPECT_GT(fBridge, 20 * std::max(fUniform, 1e-3));
}

TEST_F(SamplerDistribution, ObstacleBasedSamplesLieOnObstacleBoundaries) {
    auto sampler = allocValidSampler(problem.si.get(), ValidSamplerKind::ObstacleBased);
    const Draws obstacle = draw(*sampler, problem.si, 2000, 20000);
    ASSERT_EQ(obstacle.points.size(), 2000u);
    // The walk from a valid to an invalid state stops within one validity-checking step of the wall.
    const double near = 1.01 * env->checkStep();
    auto nearWall = [&](const assets::Vec2& p) { return distanceToObstacles(*env, p) <= near; };
    const double fObstacle = fraction(obstacle.points, nearWall);
    const double fUniform = fraction(uniform, nearWall);
    RecordProperty("obstacle_near_wall", std::to_string(fObstacle));
    RecordProperty("uniform_near_wall", std::to_string(fUniform));
    EXPECT_GT(fObstacle, 0.95);
    EXPECT_LT(fUniform, 0.1);
}

TEST_F(SamplerDistribution, GaussianSamplesLieNearSurfaces) {
    auto sampler = allocValidSampler(problem.si.get(), ValidSamplerKind::Gaussian);
    const Draws gaussian = draw(*sampler, problem.si, 2000, 20000);
    ASSERT_EQ(gaussian.points.size(), 2000u);
    // OMPL's default standard deviation: 0.1 x the maximum extent (the 141 diagonal): 14.1.
    const double sigma = 0.1 * problem.si->getMaximumExtent();
    auto nearSurface = [&](const assets::Vec2& p) { return distanceToObstacles(*env, p) <= 0.5 * sigma; };
    const double fGaussian = fraction(gaussian.points, nearSurface);
    const double fUniform = fraction(uniform, nearSurface);
    RecordProperty("gaussian_near_surface", std::to_string(fGaussian));
    RecordProperty("uniform_near_surface", std::to_string(fUniform));
    // A plane surface gives about 50 % within sigma / 2 (uniform: the 2 x 7 strips, about 16 %).
    EXPECT_GT(fGaussian, 0.4);
    EXPECT_GT(fGaussian, 2.0 * fUniform);
}

TEST(SamplerRrt, DeclaresOmplDefaultsAsParameters) {
    auto problem = assets::makeProblem2D(*gapWorld());
    for (auto kind : {ValidSamplerKind::Bridge, ValidSamplerKind::Gaussian, ValidSamplerKind::ObstacleBased}) {
        SamplerRrt planner(problem.si, kind);
        auto& params = planner.params();
        EXPECT_TRUE(params.hasParam("range"));
        EXPECT_EQ(params["goal_bias"].getValue(), "0.05");
        EXPECT_EQ(params["nr_attempts"].getValue(), "100");
        EXPECT_EQ(params.hasParam("stddev"), kind != ValidSamplerKind::ObstacleBased);
        EXPECT_NEAR(planner.getStdDev(), 0.1 * problem.si->getMaximumExtent(), 1e-12);
    }
}

// Each registered sampler RRT crosses the 2-D gap and really draws from its sampler.
class SamplerRrtPlans : public ::testing::TestWithParam<std::string> {};

TEST_P(SamplerRrtPlans, CrossesTheNarrowGap) {
    ompl::RNG::setSeed(21);
    auto problem = assets::makeProblem2D(*gapWorld());
    ob::PlannerPtr planner = plannerRegistry().create(GetParam(), PlannerContext{problem.si, 100.0, nullptr});
    planner->setProblemDefinition(problem.pdef);
    planner->setup();
    ASSERT_EQ(planner->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    auto* rrt = dynamic_cast<SamplerRrt*>(planner.get());
    ASSERT_NE(rrt, nullptr);
    EXPECT_GT(rrt->samplerCalls(), 0u);
    EXPECT_LE(rrt->samplerFailures(), rrt->samplerCalls());
    ob::PlannerData data(problem.si);
    planner->getPlannerData(data);
    EXPECT_EQ(data.numVertices(), rrt->treeSize());  // the goal vertex is a tree vertex
}

INSTANTIATE_TEST_SUITE_P(Registry, SamplerRrtPlans, ::testing::Values("rrt-bridge", "rrt-gaussian", "rrt-obstacle"),
                         [](const auto& info) {
                             std::string n = info.param;
                             for (auto& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });
