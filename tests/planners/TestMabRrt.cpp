#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "AnalyticProblems.h"
#include "MabRrtTestUtil.h"
#include "planners/MabRrt.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace test = unbolt::planners::test;
using unbolt::planners::MabRrt;
using unbolt::planners::MabRrtParams;
using namespace unbolt::planners::test::mabrrt;

namespace {

struct Quiet : ::testing::Environment {
    void SetUp() override {
        ompl::msg::setLogLevel(std::getenv("UNBOLT_TEST_DEBUG") ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN);
    }
};
const auto* const kQuiet = ::testing::AddGlobalTestEnvironment(new Quiet);

// The bore with the goal moved out of reach (z >= 1000): the planner can only time out.
test::AnalyticProblem unreachableBore() {
    auto p = test::makeBore();
    class Never : public ob::GoalRegion {
    public:
        using ob::GoalRegion::GoalRegion;
        double distanceGoal(const ob::State*) const override { return 1.0; }
    };
    p.pdef->setGoal(std::make_shared<Never>(p.si));
    return p;
}

}  // namespace

TEST(MabRrt, SolvesTheThreeTunnels) {
    for (double width : {5.0, 10.0, 15.0})
        for (std::uint_fast32_t seed = 1; seed <= 10; ++seed) {
            test::seed(seed);
            expectSolves(test::makeTunnel(width), seed);
        }
}

TEST(MabRrt, SolvesTheAnalyticBore) {
    for (std::uint_fast32_t seed = 1; seed <= 10; ++seed) {
        test::seed(100 + seed);
        expectSolves(test::makeBore(), seed);
    }
}

TEST(MabRrt, SolvesTheAnalyticBoreInSE3) {
    for (std::uint_fast32_t seed = 1; seed <= 5; ++seed) {
        test::seed(200 + seed);
        auto p = test::makeBoreSE3();
        expectSolves(p, seed);
    }
}

TEST(MabRrt, PaperVersionSolvesTheTunnelsAndTheBore) {
    for (std::uint_fast32_t seed = 1; seed <= 5; ++seed) {
        test::seed(400 + seed);
        expectSolves(test::makeTunnel(5.0), seed, 10.0, MabRrtParams::paper());
        test::seed(500 + seed);
        expectSolves(test::makeBore(), seed, 10.0, MabRrtParams::paper());
    }
}

TEST(MabRrt, BoreSearchFindsTheClearanceScaleAndTheBoreAxis) {
    test::seed(300);
    auto p = test::makeBore();
    auto planner = makePlanner(p, MabRrtParams::paper());
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_DOUBLE_EQ(planner->sceneScaleInUse(), 70.0);  // largest side of [-20,20]^2 x [-10,60]
    const auto& search = planner->scaleSearchResult();
    EXPECT_TRUE(search.converged);
    EXPECT_DOUBLE_EQ(search.history.front().radius, 7.0);  // r0 = 0.1 L
    EXPECT_LT(search.radius, 0.2);
    EXPECT_GT(planner->rStar(), search.radius);  // r* grew along the bore
    EXPECT_GT(planner->axis()[2], 0.99);         // +z: out of the bore
    // The escape came from the pc-positive arm; pc-negative pushes into the block and never succeeds.
    EXPECT_GT(planner->armValid()[MabRrt::kPcPositive], 0u);
    EXPECT_EQ(planner->armValid()[MabRrt::kPcNegative], 0u);
}

TEST(MabRrt, SameSeedSameTree) {
    for (Builder build : {+[] { return test::makeBore(); }, +[] { return test::makeTunnel(10.0); }}) {
        test::seed(42);
        auto a = build();
        auto pa = makePlanner(a);
        pa->solve(10.0);
        const auto first = vertexCoordinates(a, *pa);
        test::seed(42);
        auto b = build();
        auto pb = makePlanner(b);
        pb->solve(10.0);
        const auto second = vertexCoordinates(b, *pb);
        ASSERT_GT(first.size(), 3u);
        EXPECT_EQ(first, second);
        EXPECT_EQ(pa->iterations(), pb->iterations());
    }
}

TEST(MabRrt, BurnInSamplesAreChildrenOfTheStart) {
    test::seed(43);
    auto p = unreachableBore();
    auto planner = makePlanner(p);
    planner->solve(0.05);
    ob::PlannerData data(p.si);
    planner->getPlannerData(data);
    ASSERT_EQ(data.numStartVertices(), 1u);
    const unsigned int start = data.getStartIndex(0);
    std::size_t burnIn = 0;
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
        if (data.getVertex(i).getTag() != MabRrt::kTagBurnIn) continue;
        ++burnIn;
        EXPECT_TRUE(data.edgeExists(start, i));
    }
    EXPECT_EQ(burnIn, planner->scaleSearchResult().validPoints.size());
    EXPECT_GT(burnIn, 0u);
}

TEST(MabRrt, ClearThenSolveAgain) {
    test::seed(44);
    auto p = test::makeTunnel(5.0);
    auto planner = makePlanner(p, MabRrtParams::paper());  // the scale search runs (no axis probe solves it first)
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    planner->clear();
    EXPECT_EQ(planner->treeSize(), 0u);
    EXPECT_EQ(planner->iterations(), 0u);
    EXPECT_FALSE(planner->initialised());
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(planner->initialised());
    EXPECT_TRUE(p.pdef->hasExactSolution());
}

TEST(MabRrt, RepeatedSolveContinuesTheTree) {
    test::seed(45);
    auto p = unreachableBore();
    auto planner = makePlanner(p);
    EXPECT_EQ(planner->solve(0.1), ob::PlannerStatus::TIMEOUT);
    const std::size_t nodes = planner->treeSize();
    const std::size_t iters = planner->iterations();
    const auto steps = planner->scaleSearchResult().history.size();
    ASSERT_GT(iters, 0u);
    EXPECT_EQ(planner->solve(0.1), ob::PlannerStatus::TIMEOUT);
    EXPECT_GT(planner->iterations(), iters);
    EXPECT_GE(planner->treeSize(), nodes);
    EXPECT_EQ(planner->scaleSearchResult().history.size(), steps);  // the scale search ran once
    EXPECT_FALSE(p.pdef->hasSolution());
}

TEST(MabRrt, TinyBudgetReturnsPromptlyWithoutSolution) {
    test::seed(46);
    auto p = test::makeBore();
    auto planner = makePlanner(p, MabRrtParams::paper());  // mabrrt's axis probes can solve the bore in 10 us
    const auto t0 = std::chrono::steady_clock::now();
    const auto status = planner->solve(1e-5);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(p.pdef->hasSolution());
    EXPECT_LT(elapsed, 0.5);
    // An already-expired condition also returns at once, then a real budget still solves.
    EXPECT_EQ(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
    EXPECT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(MabRrt, TimesOutOnAnUnreachableGoal) {
    test::seed(47);
    auto p = unreachableBore();
    auto planner = makePlanner(p);
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(planner->solve(0.3), ob::PlannerStatus::TIMEOUT);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(elapsed, 1.5);
    EXPECT_GT(planner->treeSize(), 1u);
}

TEST(MabRrt, InvalidStartIsReported) {
    test::seed(48);
    auto p = test::makeBore();
    p.pdef->clearStartStates();
    ob::ScopedState<> inside(p.si->getStateSpace());
    inside = std::vector<double>{1.0, 0.0, 10.0};  // 1 mm off-axis inside the bore: collides
    p.pdef->addStartState(inside);
    auto planner = makePlanner(p);
    EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::INVALID_START);
}

TEST(MabRrt, StartAlreadyInTheGoal) {
    test::seed(49);
    auto p = test::makeBore();
    p.pdef->clearStartStates();
    ob::ScopedState<> out(p.si->getStateSpace());
    out = std::vector<double>{0.0, 0.0, 40.0};
    p.pdef->addStartState(out);
    auto planner = makePlanner(p);
    EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(MabRrt, DeclaresThePaperParametersWithTheirDefaults) {
    auto p = test::makeTunnel(5.0);
    MabRrt planner(p.si);
    auto& params = planner.params();
    auto value = [&](const std::string& name) { return std::stod(params[name].getValue()); };
    // OMPL prints parameter values with 6 significant digits: compare relatively.
    auto near = [&](const std::string& name, double expected) {
        EXPECT_NEAR(value(name), expected, 1e-5 * std::abs(expected)) << name;
    };
    near("fibo_jitter", M_PI / 8);
    near("r0_fraction", 0.1);
    near("rmin_fraction", 1e-7);
    near("rmax_fraction", 2.5);
    near("batch_size", 64);
    near("growth", std::exp(0.7));
    near("shrink", std::exp(0.9));
    near("max_steps", 50);
    near("alpha_min", 0.1);
    near("alpha_max", 0.5);
    near("window", 256);
    near("beta", std::sqrt(2.0));
    near("reward_uniform", 1e8);
    near("reward_pca", 5.0);
    near("delta", 1.0);
    near("burn_in_min_samples", 64);
    near("pca_isotropy_ratio", 1.5);
    EXPECT_DOUBLE_EQ(planner.getGrowth(), std::exp(0.7));
    EXPECT_DOUBLE_EQ(planner.getShrink(), std::exp(0.9));
    EXPECT_DOUBLE_EQ(planner.getBeta(), std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(planner.getFiboJitter(), M_PI / 8);
    for (const char* name : {"rstar_from_tree", "rstar_shrink_after", "range", "goal_bias", "scene_scale", "cylinder_radius_quantile", "cylinder_radius_floor",
                             "trace", "axis_probes", "axis_probe_depth", "axis_probe_budget", "axis_probe_min_travel",
                             "connect_arms", "connect_first", "connect_min_progress", "reward_connect", "reanchor",
                             "reanchor_backward_cos", "reanchor_batches"})
        EXPECT_TRUE(params.hasParam(name)) << name;
    EXPECT_TRUE(planner.params().setParam("window", "64"));
    EXPECT_EQ(planner.getWindow(), 64u);
}

TEST(MabRrt, TraceRecordsEveryIterationAndWritesCsv) {
    test::seed(50);
    auto p = test::makeTunnel(5.0);
    auto planner = makePlanner(p, MabRrtParams::paper());
    planner->setTrace(true);
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto& rows = planner->trace().rows();
    ASSERT_EQ(rows.size(), planner->iterations());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(rows[i].iteration, i + 1);
        EXPECT_EQ(rows[i].scores.size(), 3u);
        EXPECT_EQ(rows[i].axis.size(), 2u);
        if (!rows[i].valid) {
            EXPECT_EQ(rows[i].reward, 0.0);
        }
        // The chosen arm had the best score (lowest index on ties).
        for (std::size_t b = 0; b < 3; ++b) EXPECT_LE(rows[i].scores[b], rows[i].scores[static_cast<std::size_t>(rows[i].arm)]);
    }
    const std::string path = ::testing::TempDir() + "mabrrt_trace.csv";
    planner->trace().writeCsv(path);
    std::ifstream in(path);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "iteration,arm,arm_name,valid,reward,score_0,score_1,score_2,r_star,axis_0,axis_1");
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line);) ++lines;
    EXPECT_EQ(lines, rows.size());
    std::remove(path.c_str());
    EXPECT_THROW(planner->trace().writeCsv("/nonexistent-dir/x.csv"), std::runtime_error);

    planner->clear();
    planner->setTrace(false);
    p.pdef->clearSolutionPaths();
    planner->solve(10.0);
    EXPECT_TRUE(planner->trace().empty());
}

TEST(MabRrt, SceneScaleIsUnitInvariant) {
    // The bore in millimetres and the same bore in metres: same seed, same decisions.
    test::BoreSpec mm;
    test::BoreSpec m = mm;
    const double k = 1e-3;
    m.clearance *= k;
    m.depth *= k;
    m.lateralBound *= k;
    m.zLow *= k;
    m.zHigh *= k;
    test::seed(51);
    auto a = test::makeBore(mm);
    auto pa = makePlanner(a, MabRrtParams::paper());  // the scale search runs
    ASSERT_EQ(pa->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    test::seed(51);
    auto b = test::makeBore(m);
    auto pb = makePlanner(b, MabRrtParams::paper());
    ASSERT_EQ(pb->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(pb->scaleSearchResult().radius, k * pa->scaleSearchResult().radius, 1e-9 * k);
    EXPECT_EQ(pa->scaleSearchResult().history.size(), pb->scaleSearchResult().history.size());
}

TEST(MabRrt, SpaceWithoutTranslationFallsBackToUniformRrt) {
    test::seed(52);
    auto space = std::make_shared<ob::SO2StateSpace>();
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::SO2StateSpace> start(space), goal(space);
    start->value = 0.0;
    goal->value = 3.0;
    pdef->setStartAndGoalStates(start, goal, 0.05);
    auto planner = std::make_shared<MabRrt>(si);
    planner->setProblemDefinition(pdef);
    planner->setup();
    EXPECT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->armPulls()[MabRrt::kPcPositive], 0u);
}

TEST(MabRrt, PaperParametersTurnEveryExtensionOff) {
    const MabRrtParams paper = MabRrtParams::paper(), best;
    EXPECT_EQ(paper.burnInMinSamples, 0u);  // Alg. 1 exactly
    EXPECT_EQ(paper.isotropyRatio, 1.0);
    EXPECT_FALSE(paper.axisProbes);
    EXPECT_FALSE(paper.connectArms);
    EXPECT_FALSE(paper.connectFirst);
    EXPECT_FALSE(paper.reanchor);
    EXPECT_EQ(best.burnInMinSamples, 64u);
    EXPECT_TRUE(best.axisProbes && best.connectArms && best.rStarFromTree && best.rStarShrinkAfter > 0);
    EXPECT_FALSE(paper.rStarFromTree);
    EXPECT_EQ(paper.rStarShrinkAfter, 0u);
    // The issue-14/15 additions: no slides, no rotation in the paper's version; on in mabrrt.
    EXPECT_EQ(paper.probeSlides, 0u);
    EXPECT_FALSE(paper.connectSlides || paper.rotation || paper.rotationArm || paper.turnProbes);
    EXPECT_EQ(paper.connectEndProbes, 0u);
    EXPECT_TRUE(best.probeSlides > 0 && best.rotation && best.turnProbes);
    EXPECT_EQ(best.probeFrame, MabRrtParams::kFrameGiven);  // the registry's face-normal axes, else random
    EXPECT_EQ(paper.backoffContacts, 0.0);  // fewer probe checks (issue 14): off in the paper's version
    EXPECT_FALSE(paper.slidesLast);
    EXPECT_TRUE(best.backoffContacts > 0.0 && best.slidesLast);
    // Everything else is the same value in both (one copy of the defaults).
    EXPECT_EQ(paper.batchSize, best.batchSize);
    EXPECT_EQ(paper.growth, best.growth);
    EXPECT_EQ(paper.rewardPca, best.rewardPca);
    EXPECT_EQ(paper.window, best.window);

    test::seed(53);
    auto p = test::makeBore();
    auto planner = makePlanner(p, paper);
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->armCount(), 3u);
    EXPECT_EQ(planner->stats().axisProbes, 0u);
    EXPECT_EQ(planner->stats().connectChecks, 0u);
    EXPECT_EQ(planner->armPulls()[MabRrt::kConnectPositive] + planner->armPulls()[MabRrt::kConnectNegative], 0u);
    EXPECT_GT(planner->iterations(), 0u);
}

TEST(MabRrt, SetupRejectsBadScaleSearchParameters) {
    auto p = test::makeBore();
    auto bad = [&](const char* name, const char* value) {
        MabRrt planner(p.si);
        planner.setProblemDefinition(p.pdef);
        ASSERT_TRUE(planner.params().setParam(name, value)) << name;
        EXPECT_THROW(planner.setup(), ompl::Exception) << name << " = " << value;
    };
    bad("batch_size", "0");
    bad("growth", "0.9");
    bad("shrink", "1");
    bad("alpha_min", "0.6");
    bad("rmin_fraction", "0");
    bad("r0_fraction", "0");
    MabRrt good(p.si);
    good.setProblemDefinition(p.pdef);
    EXPECT_NO_THROW(good.setup());
}

MabRrtParams worldAxes() {
    MabRrtParams params;
    params.probeFrame = MabRrtParams::kFrameWorld;
    return params;
}

TEST(MabRrt, AxisProbesSolveTheStraightBoreWithoutTheScaleSearch) {
    for (const bool nearerFirst : {false, true})
        for (std::uint_fast32_t seed = 1; seed <= 3; ++seed) {
            test::seed(600 + seed);
            auto p = test::makeBore();
            MabRrtParams params = worldAxes();
            params.nearerFirst = nearerFirst;
            auto planner = expectSolves(p, seed, 10.0, params);
            // +-x and +-y are blocked at once, +z is the way out: 5 probes, no RRT iteration, no scale search.
            // Nearer first, -z (the bounds are nearer below the bore's floor) is tried before +z: 6.
            EXPECT_EQ(planner->stats().axisProbes, nearerFirst ? 6u : 5u);
            EXPECT_EQ(planner->iterations(), 0u);
            EXPECT_TRUE(planner->scaleSearchResult().history.empty());
        }
}

TEST(MabRrt, AxisProbesFollowAnLPassage) {
    test::seed(61);
    auto p = test::makeLPassage();
    auto planner = expectSolves(p, 61, 10.0, worldAxes());
    EXPECT_EQ(planner->iterations(), 0u);  // the probes alone: +x to the corner, then +z
    EXPECT_LE(planner->stats().axisProbes, 12u);
    auto path = p.pdef->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_EQ(path->getStateCount(), 3u);
    // One probe in a row cannot solve it: with depth 1 the RRT loop has to run.
    test::seed(61);
    auto q = test::makeLPassage();
    MabRrtParams shallow = worldAxes();
    shallow.axisProbeDepth = 1;
    auto one = makePlanner(q, shallow);
    one->solve(0.05);
    EXPECT_EQ(one->stats().axisProbes, 6u);
    EXPECT_GT(one->iterations(), 0u);
}

TEST(MabRrt, ConnectArmsSolveATiltedBoreTheAxisProbesMiss) {
    for (std::uint_fast32_t seed = 1; seed <= 3; ++seed) {
        test::seed(700 + seed);
        auto p = test::makeTiltedBore(0.5);
        auto planner = expectSolves(p, seed, 10.0, withoutAxisProbes());
        EXPECT_GT(planner->armValid()[MabRrt::kConnectPositive], 0u) << "seed " << seed;
        EXPECT_GT(planner->stats().connectChecks, 0u);
    }
}

TEST(MabRrt, SameSeedSameTreeWithConnectArmsAndReanchoring) {
    for (Builder build : {+[] { return test::makeTiltedBore(0.5); }, +[] { return test::makeLPassage(); }}) {
        test::seed(77);
        auto a = build();
        // Stopped by an iteration count, not a clock: both runs make the same iterations.
        auto pa = makePlanner(a, withoutAxisProbes(true));
        solveIterations(*pa, 1500);
        test::seed(77);
        auto b = build();
        auto pb = makePlanner(b, withoutAxisProbes(true));
        solveIterations(*pb, 1500);
        const auto first = vertexCoordinates(a, *pa), second = vertexCoordinates(b, *pb);
        ASSERT_GT(first.size(), 3u);
        EXPECT_EQ(first, second);
        EXPECT_EQ(pa->iterations(), pb->iterations());
        EXPECT_EQ(pa->stats().reanchors, pb->stats().reanchors);
    }
}

TEST(MabRrt, RStarNeverRunsAheadOfTheTree) {
    // The heavy tail of the paper's version: r* follows r_sample, runs past where the tree is, and every
    // later cylinder sample fails. mabrrt's r* stays within the tree's reach along the axis.
    MabRrtParams params = withoutAxisProbes();
    params.connectArms = false;  // only the paper's three arms, with rstar_from_tree / rstar_shrink_after
    test::seed(81);
    auto p = unreachableBore();
    auto planner = makePlanner(p, params);
    solveIterations(*planner, 3000);
    ob::PlannerData data(p.si);
    planner->getPlannerData(data);
    double reach = 0.0;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
        reach = std::max(reach, std::abs(data.getVertex(i).getState()->as<ob::RealVectorStateSpace::StateType>()->values[2]));
    EXPECT_GT(planner->armValid()[MabRrt::kPcPositive], 0u);
    EXPECT_LE(planner->rStar(), reach + 1e-9);
    EXPECT_GE(planner->rStar(), planner->scaleSearchResult().radius);
}

TEST(MabRrt, ProbesSolveTheLPassageUnderAnyRotationOfTheScene) {
    // No reliance on the world axes: the same L passage, turned by random rigid rotations, is solved by the
    // probes alone (a random frame, slid along the walls' tangents), with a bounded number of motion checks.
    std::vector<std::size_t> checks;
    for (std::uint_fast32_t seed = 1; seed <= 6; ++seed) {
        test::seed(900 + seed);
        auto p = test::makeRotatedLPassage(seed == 1 ? test::identityRotation() : test::randomRotation(seed));
        auto planner = expectSolves(p, seed, 1.0);
        EXPECT_EQ(planner->iterations(), 0u) << "seed " << seed;
        EXPECT_GT(planner->stats().slides, 0u) << "seed " << seed;
        EXPECT_LE(planner->motionChecks(), 1500u) << "seed " << seed;
        checks.push_back(planner->motionChecks());
        std::printf("seed %u: probes %zu, slides %zu (%zu tests), probe checks %zu, iterations %zu\n",
                    static_cast<unsigned>(seed), planner->stats().axisProbes, planner->stats().slides,
                    planner->stats().slideChecks, planner->stats().axisProbeChecks, planner->iterations());
    }
    std::sort(checks.begin(), checks.end());
    std::printf("rotated L passage: motion checks %zu .. %zu (median %zu)\n", checks.front(), checks.back(),
                checks[checks.size() / 2]);
}

TEST(MabRrt, WithoutSlidesARandomFrameMissesTheRotatedLPassage) {
    // The slides are what makes the probes frame-free: straight probes along a random frame stop at once.
    test::seed(905);
    auto p = test::makeRotatedLPassage(test::randomRotation(5));
    MabRrtParams params;
    params.probeSlides = 0;
    params.connectSlides = false;
    auto planner = makePlanner(p, params);
    solveIterations(*planner, 200);
    EXPECT_FALSE(p.pdef->hasExactSolution());
    EXPECT_EQ(planner->stats().slides, 0u);
}
