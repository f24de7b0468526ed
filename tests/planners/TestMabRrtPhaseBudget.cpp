// MabRrt's phase budget (planners/mabrrt/PhaseBudget.h): the phases before the RRT loop (probes, scans, walks,
// the scale search) use at most phase_share of time_limit, or phase_checks checks without one, so the loop
// starts. The clock here is fake: each motion check costs one "second", so a share in seconds is a share in
// checks and nothing depends on the machine's speed.
#include <gtest/gtest.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <cstddef>
#include <memory>

#include "AnalyticProblems.h"
#include "MabRrtTestUtil.h"
#include "planners/MabRrt.h"
#include "planners/mabrrt/PhaseBudget.h"

namespace {

namespace ob = ompl::base;
namespace test = unbolt::planners::test;
using unbolt::planners::MabRrt;
using unbolt::planners::MabRrtParams;
using unbolt::planners::mabrrt::PhaseBudget;

std::size_t motionsChecked(const ob::SpaceInformationPtr& si) {
    const auto& mv = si->getMotionValidator();
    return mv->getValidMotionCount() + mv->getInvalidMotionCount();
}

/// The key in its lock in SE(3) with a long keyway: the axis probes, their turn probes and the three scale
/// searches cost thousands of motion checks before the loop's first iteration.
test::AnalyticProblem expensivePhases() { return test::makeKeyInLock(0.6, 0.05, 0.02, 10.0, 2.0); }

struct Outcome {
    std::size_t iterations{0};
    std::size_t checksBeforeLoop{0};
    std::size_t slotsCut{0};
    bool solved{false};
};

/// Plans until `stopAt` fake seconds (motion checks) with the fake clock.
Outcome plan(const MabRrtParams& params, std::size_t stopAt) {
    test::seed(3501);
    auto p = expensivePhases();
    auto planner = std::make_shared<MabRrt>(p.si, params);
    const ob::SpaceInformationPtr si = p.si;
    const std::size_t c0 = motionsChecked(si);
    planner->setPhaseClock([si, c0] { return static_cast<double>(motionsChecked(si) - c0); });
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    const auto status =
        planner->solve(ob::PlannerTerminationCondition([si, c0, stopAt] { return motionsChecked(si) - c0 >= stopAt; }));
    return {planner->iterations(), planner->phaseBudgetStats().checks, planner->phaseBudgetStats().slotsCut,
            status == ob::PlannerStatus::EXACT_SOLUTION};
}

constexpr std::size_t kLimit = 1500;  // fake seconds: checks

TEST(MabRrtPhaseBudget, WithoutABudgetThePhasesUseTheWholeRun) {
    MabRrtParams params;
    params.phaseShare = 0.0;
    params.timeLimit = kLimit;
    const Outcome run = plan(params, kLimit);
    EXPECT_FALSE(run.solved);
    EXPECT_EQ(run.iterations, 0u) << "the scene's phases must cost more than the run for this test to mean anything";
}

TEST(MabRrtPhaseBudget, TheLoopStartsWithinTheShareOfTheTimeLimit) {
    MabRrtParams params;
    params.timeLimit = kLimit;  // phase_share 0.1: 150 checks
    params.phaseMinChecks = 0;
    const Outcome run = plan(params, kLimit);
    EXPECT_GT(run.iterations, 0u);
    EXPECT_GT(run.slotsCut, 0u);
    // A slot ends at the first poll past its share: one probe or one batch (64 samples) later at most.
    EXPECT_LE(run.checksBeforeLoop, static_cast<std::size_t>(0.1 * kLimit) + 3 * 64);
}

TEST(MabRrtPhaseBudget, ThePhasesAreNotCutBeforePhaseMinChecks) {
    MabRrtParams params;
    params.timeLimit = kLimit;  // 150 checks of time, but at least 600 checks
    params.phaseMinChecks = 600;
    const Outcome run = plan(params, kLimit);
    EXPECT_GT(run.iterations, 0u);
    EXPECT_GE(run.checksBeforeLoop, 600u);
    EXPECT_LE(run.checksBeforeLoop, 600u + 3 * 64);
}

TEST(MabRrtPhaseBudget, WithoutATimeLimitThePhasesStopAtPhaseChecks) {
    MabRrtParams params;
    params.phaseChecks = 200;
    const Outcome run = plan(params, kLimit);
    EXPECT_GT(run.iterations, 0u);
    EXPECT_GT(run.slotsCut, 0u);
    EXPECT_LE(run.checksBeforeLoop, 200u + 3 * 64);
}

TEST(MabRrtPhaseBudget, ThePaperVariantHasNoBudget) {
    const MabRrtParams paper = MabRrtParams::paper();
    EXPECT_EQ(paper.phaseShare, 0.0);
    EXPECT_EQ(paper.phaseChecks, 0u);
    EXPECT_EQ(paper.phaseMinChecks, 0u);
    MabRrt planner(expensivePhases().si, paper);
    EXPECT_TRUE(planner.params().hasParam("time_limit"));
    EXPECT_TRUE(planner.params().hasParam("phase_share"));
    EXPECT_TRUE(planner.params().hasParam("phase_checks"));
}

TEST(PhaseBudget, ASlotMayUseWhatIsLeftButHalfAShareForEachSlotAfterIt) {
    EXPECT_DOUBLE_EQ(PhaseBudget::slotShare(1), 1.0);
    EXPECT_DOUBLE_EQ(PhaseBudget::slotShare(4), 5.0 / 8.0);
    double now = 0.0;
    std::size_t checks = 0;
    const ob::PlannerTerminationCondition never([] { return false; });
    PhaseBudget budget({8.0, 0}, [&] { return now; }, [&] { return checks; }, never);
    budget.beginSlot(4);  // 8 x 5/8
    now = 4.9;
    EXPECT_FALSE(budget.stop()());
    now = 5.0;
    EXPECT_TRUE(budget.stop()());
    budget.endSlot();
    EXPECT_EQ(budget.slotsCut(), 1u);
    now = 5.5;            // the first slot overran a little
    budget.beginSlot(3);  // 5.5 + 2.5 x 4/6
    now = 6.0;
    EXPECT_FALSE(budget.stop()());
    budget.endSlot();  // done early: the rest passes on
    EXPECT_EQ(budget.slotsCut(), 1u);
    budget.beginSlot(2);  // 6 + 2 x 3/4 = 7.5
    now = 7.4;
    EXPECT_FALSE(budget.stop()());
    now = 7.6;
    EXPECT_TRUE(budget.stop()());
    const auto search = budget.stopAfterFirstPoll();
    EXPECT_FALSE(search());  // one batch even past the share
    EXPECT_TRUE(search());
    budget.endSlot();
    budget.beginSlot(1);  // the last slot: all that is left
    now = 7.9;
    EXPECT_FALSE(budget.stop()());
    now = 8.0;
    EXPECT_TRUE(budget.stop()());
    EXPECT_TRUE(budget.used());
}

TEST(PhaseBudget, ChecksWhenNoTimeIsGivenAndTheRunsStopAlways) {
    double now = 0.0;
    std::size_t checks = 100;
    bool runOver = false;
    const ob::PlannerTerminationCondition outer([&] { return runOver; });
    PhaseBudget budget({0.0, 40}, [&] { return now; }, [&] { return checks; }, outer);
    budget.beginSlot(2);  // 40 x 3/4
    checks = 129;
    now = 1e9;  // the clock does not count without a time limit
    EXPECT_FALSE(budget.stop()());
    checks = 130;
    EXPECT_TRUE(budget.stop()());
    checks = 100;
    runOver = true;
    EXPECT_TRUE(budget.stopAfterFirstPoll()());  // the run's own stop is never ignored
    EXPECT_TRUE(budget.outerStopped());
    PhaseBudget none({0.0, 0}, [&] { return now; }, [&] { return checks; }, ob::PlannerTerminationCondition([] { return false; }));
    none.beginSlot(1);
    checks = 1000000;
    EXPECT_FALSE(none.limited());
    EXPECT_FALSE(none.stop()());
}

}  // namespace
