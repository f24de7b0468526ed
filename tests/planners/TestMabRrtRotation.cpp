// MabRrt in SE(3) (issue 15): the angular scale search, screw PCA and turn probes on the analytic key and
// bayonet, and that rotation changes nothing in R^3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "AnalyticProblems.h"
#include "AnalyticScrew.h"
#include "MabRrtTestUtil.h"
#include "planners/MabRrt.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace test = unbolt::planners::test;
using unbolt::planners::MabRrtParams;
using namespace unbolt::planners::test::mabrrt;

namespace {

/// The largest turn about z along the solution path; every motion of it must pass the validator.
double turnOfValidSolution(const test::AnalyticProblem& p) {
    const auto path = p.pdef->getSolutionPath()->as<og::PathGeometric>();
    double turned = 0.0;
    for (std::size_t i = 0; i < path->getStateCount(); ++i) {
        turned = std::max(turned, test::turnAboutZ(path->getState(i)));
        if (i + 1 < path->getStateCount()) {
            EXPECT_TRUE(p.si->checkMotion(path->getState(i), path->getState(i + 1))) << "motion " << i;
        }
    }
    return turned;
}

TEST(MabRrt, TurnsTheKeyThenPullsItOut) {
    // Rotation in MAB-RRT: the angular scale search finds w* on the same validity band, the PCA over
    // (translation, rho x rotation vector) and the rotation arm find the turn; no pure translation solves it.
    for (std::uint_fast32_t seed = 1; seed <= 3; ++seed) {
        test::seed(1000 + seed);
        auto p = test::makeKeyInLock();
        auto planner = expectSolves(p, seed, 10.0);
        ASSERT_TRUE(planner->rotationInUse());
        EXPECT_GT(planner->angularRadius(), 0.0);
        EXPECT_LE(planner->angularRadius(), 3.15);
        EXPECT_NEAR(planner->rotationScale(), planner->scaleSearchResult().radius / planner->angularRadius(), 1e-12);
        EXPECT_EQ(planner->axis().size(), 6);
        if (!p.pdef->hasExactSolution()) continue;
        const auto& states = p.pdef->getSolutionPath()->as<og::PathGeometric>()->getStates();
        double turned = 0.0;
        for (const auto* st : states) turned = std::max(turned, std::abs(test::turnAboutZ(st)));
        EXPECT_GT(turned, 0.5) << "seed " << seed;  // the key turned (0.6 rad needed)
        std::printf("key in lock seed %u: %zu iterations, %zu motion checks, w* %.4g rad, rho %.4g\n",
                    static_cast<unsigned>(seed), planner->iterations(), planner->motionChecks(),
                    planner->angularRadius(), planner->rotationScale());
    }
}

TEST(MabRrt, TurnProbesSolveTheBayonet) {
    // Push, turn, pull: a translation probe pushes to the bottom, a turn probe about that leg's direction turns
    // the lugs free, and the probes from there pull out, before any RRT iteration.
    for (std::uint_fast32_t seed = 1; seed <= 3; ++seed) {
        test::seed(1200 + seed);
        auto p = test::makeKeyInLock(0.6, 0.05, 0.02, 10.0, 2.0);
        auto planner = expectSolves(p, seed, 10.0);
        EXPECT_GT(planner->stats().turnProbes, 0u);
        EXPECT_EQ(planner->iterations(), 0u) << "seed " << seed;
        std::printf("bayonet seed %u: %zu probes (%zu turns), %zu motion checks\n", static_cast<unsigned>(seed),
                    planner->stats().axisProbes, planner->stats().turnProbes, planner->motionChecks());
    }
}

TEST(MabRrt, WithoutRotationTheKeyStaysLocked) {
    // rotation off: the arms keep the start's orientation; only the uniform arm turns, and not in time.
    test::seed(1100);
    auto p = test::makeKeyInLock();
    MabRrtParams params;
    params.rotation = false;
    auto planner = makePlanner(p, params);
    solveIterations(*planner, 3000);
    EXPECT_FALSE(planner->rotationInUse());
    EXPECT_EQ(planner->axis().size(), 3);
    EXPECT_FALSE(p.pdef->hasExactSolution());
}

// The scene's face-normal axes as the registry gives them: the bolt's axis last (R's columns x, y, z).
std::vector<Eigen::VectorXd> frameOf(const std::array<double, 9>& r) {
    std::vector<Eigen::VectorXd> out;
    for (int c = 0; c < 3; ++c) out.push_back((Eigen::VectorXd(3) << r[c], r[3 + c], r[6 + c]).finished());
    return out;
}

// mabrrt with `params` on `p`, probing along the identity frame (the scene's axes), solved for up to 10 s.
std::shared_ptr<unbolt::planners::MabRrt> solvedInIdentityFrame(const test::AnalyticProblem& p, const MabRrtParams& params) {
    auto planner = makePlanner(p, params);
    planner->setProbeDirections(frameOf(test::identityRotation()));
    planner->solve(10.0);
    return planner;
}

// Total turn along a path, summed segment by segment (more than pi in all).
double pathTurn(const test::AnalyticProblem& p) {
    const auto& states = p.pdef->getSolutionPath()->as<og::PathGeometric>()->getStates();
    double total = 0.0;
    const auto* so3 = p.si->getStateSpace()->as<ob::SE3StateSpace>()->getSubspace(1).get();
    for (std::size_t i = 1; i < states.size(); ++i)
        total += so3->distance(states[i - 1]->as<ob::SE3StateSpace::StateType>()->as<ob::SO3StateSpace::StateType>(1),
                               states[i]->as<ob::SE3StateSpace::StateType>()->as<ob::SO3StateSpace::StateType>(1));
    return 2.0 * total;  // OMPL's SO(3) distance is the quaternions' angle: half the turn
}

TEST(MabRrt, ScrewWalkFindsThePitchAndUnscrewsTheNut) {
    // A nut 3 turns down its thread: no translation, no single turn gets it off. The screw walk turns about
    // the bolt's axis (one of the probe directions) and finds the pitch as it goes: millimetres, metres, a
    // turned scene, another pitch, with or without the turn scan first; solved before any RRT iteration.
    struct Case {
        const char* name;
        test::ScrewSpec spec;
        bool turnScan{true};  // off: the walks after Alg. 1 (offsets spaced by r*), not the turn scan's
    };
    std::vector<Case> cases;
    cases.push_back({"mm", test::ScrewSpec{}});
    test::ScrewSpec metres;
    metres.unit = 1e-3;
    cases.push_back({"metres", metres});
    test::ScrewSpec turned;
    turned.rotation = test::randomRotation(7);
    cases.push_back({"turned scene", turned});
    test::ScrewSpec fine;
    fine.pitch = 1.25;
    fine.axialPlay = 0.15;
    fine.turns = 4.0;
    cases.push_back({"pitch 1.25", fine});
    cases.push_back({"after Alg. 1", test::ScrewSpec{}, false});
    for (std::uint_fast32_t seed = 1; seed <= 2; ++seed)
        for (const Case& c : cases) {
            SCOPED_TRACE(std::string(c.name) + " seed " + std::to_string(seed));
            test::seed(1300 + seed);
            auto p = test::makeScrew(c.spec);
            MabRrtParams params;
            params.turnScan = c.turnScan;
            auto planner = makePlanner(p, params);
            planner->setProbeDirections(frameOf(c.spec.rotation));
            planner->solve(20.0);
            ASSERT_TRUE(p.pdef->hasExactSolution());
            const auto path = p.pdef->getSolutionPath()->as<og::PathGeometric>();
            for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i)
                ASSERT_TRUE(p.si->checkMotion(path->getState(i), path->getState(i + 1))) << "segment " << i;
            EXPECT_EQ(planner->iterations(), 0u);
            EXPECT_GT(planner->stats().screwSteps, 0u);
            // Up the thread: turned (nearly) turns x 2 pi, at the thread's pitch per radian.
            EXPECT_GT(pathTurn(p), 2.0 * M_PI * (c.spec.turns - 0.5));
            const double pitch = c.spec.pitch * c.spec.unit / (2.0 * M_PI);
            EXPECT_NEAR(std::abs(planner->stats().screwPitch), pitch, 0.2 * pitch);
            std::printf("screw %s seed %u: %zu steps, %zu screw checks of %zu, pitch %.4g (thread %.4g)\n", c.name,
                        static_cast<unsigned>(seed), planner->stats().screwSteps, planner->stats().screwChecks,
                        planner->motionChecks(), std::abs(planner->stats().screwPitch), pitch);
        }
}

/// Keeps the planner's info lines (the log a user reads with --log-level info).
class LogLines : public ompl::msg::OutputHandler {
public:
    void log(const std::string& text, ompl::msg::LogLevel, const char*, int) override { lines.push_back(text); }
    std::vector<std::string> lines;
};

TEST(MabRrt, TheLogPrintsTheScrewWalksTurnInDegrees) {
    // The log speaks degrees, as the summaries do: the screw walks' longest turn in degrees and its pitch per
    // degree, the same quantities as the stats' radians.
    test::seed(1301);
    auto p = test::makeScrew();
    auto planner = makePlanner(p, MabRrtParams());
    planner->setProbeDirections(frameOf(test::identityRotation()));
    LogLines log;
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::useOutputHandler(&log);
    ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
    planner->solve(20.0);
    ompl::msg::setLogLevel(level);
    ompl::msg::restorePreviousOutputHandler();
    ASSERT_TRUE(p.pdef->hasExactSolution());
    const std::string* walks = nullptr;
    for (const std::string& line : log.lines)
        if (line.find("screw walks:") != std::string::npos) walks = &line;
    ASSERT_NE(walks, nullptr);
    EXPECT_EQ(walks->find(" rad"), std::string::npos) << *walks;
    double turned = 0.0, rise = 0.0, pitch = 0.0;
    const std::size_t at = walks->find("longest turned ");
    ASSERT_NE(at, std::string::npos) << *walks;
    ASSERT_EQ(std::sscanf(walks->c_str() + at, "longest turned %lf deg, rose %lf (pitch %lf per deg)", &turned, &rise,
                          &pitch),
              3)
        << *walks;
    const double radiansPerDegree = M_PI / 180.0;
    EXPECT_NEAR(pitch, planner->stats().screwPitch * radiansPerDegree, 1e-5 * std::abs(pitch)) << *walks;
    EXPECT_NEAR(rise / turned, pitch, 0.2 * std::abs(pitch)) << *walks;  // rise per degree of the same walk
    EXPECT_GT(turned, 360.0 * (test::ScrewSpec{}.turns - 0.5)) << *walks;  // up the thread's turns, in degrees
}

TEST(MabRrt, WithoutTheScrewWalkTheNutStaysOn) {
    // The control: screw_walk off (the other probes and the bandit as they are), the same budget of
    // iterations leaves the nut on its thread.
    test::seed(1310);
    auto p = test::makeScrew();
    MabRrtParams params;
    params.screwWalk = false;
    auto planner = makePlanner(p, params);
    planner->setProbeDirections(frameOf(test::identityRotation()));
    solveIterations(*planner, 2000);
    EXPECT_FALSE(p.pdef->hasExactSolution());
    EXPECT_EQ(planner->stats().screwSteps, 0u);
    EXPECT_FALSE(MabRrtParams::paper().screwWalk);
}

TEST(MabRrt, Se3ProbeClearanceKeepsThePushClearOfTheFloor) {
    // Push, turn, pull: the push leg stops at the floor (z = -push - c). In SE(3) its node backs off at least
    // se3_probe_clearance contact lengths, so the turn starts clear of the floor; with 0 (and no
    // axis_probe_backoff_contacts) it keeps only axis_probe_backoff (1e-4 L), closer than a contact length.
    const double push = 2.0, c = 0.05, contact = 0.005;
    for (const double clearance : {3.0, 0.0}) {
        test::seed(1400);
        auto p = test::makeKeyInLock(0.6, c, 0.02, 10.0, push);
        MabRrtParams params;
        params.contactLength = contact;
        params.se3ProbeClearance = clearance;
        params.backoffContacts = 0.0;
        auto planner = expectSolves(p, 1, 10.0, params);
        if (!p.pdef->hasExactSolution()) continue;
        double lowest = 0.0;
        for (const auto* st : p.pdef->getSolutionPath()->as<og::PathGeometric>()->getStates())
            lowest = std::min(lowest, st->as<ob::SE3StateSpace::StateType>()->getZ());
        const double aboveFloor = lowest + push + c;
        if (clearance > 0.0)
            EXPECT_GE(aboveFloor, clearance * contact - 1e-9);
        else
            EXPECT_LT(aboveFloor, contact);
        EXPECT_GE(aboveFloor, 0.0);
    }
}

TEST(MabRrt, TurnScanFindsAKeywayAtAnyAngle) {
    // A key whose way out is at 1.0 rad and 2.2 rad (not multiples of turn_probe_stop, pi/12): the turn scan
    // finds the angle where the key, just past its blocked pull, is valid, turns there and pulls, before any
    // RRT iteration and in fewer motion checks than the probes without it.
    for (const double turn : {1.0, 2.2}) {
        std::size_t checks[2] = {0, 0};
        for (const bool scan : {true, false}) {
            SCOPED_TRACE("turn " + std::to_string(turn) + (scan ? " scan" : " no scan"));
            test::seed(1500);
            auto p = test::makeKeyInLock(turn);
            MabRrtParams params;
            params.turnScan = scan;
            params.tiltScanFirst = 100000;  // this key turns one way only: scanned before the probes
            const auto planner = solvedInIdentityFrame(p, params);
            ASSERT_TRUE(p.pdef->hasExactSolution());
            const double turned = turnOfValidSolution(p);
            EXPECT_NEAR(turned, turn, 0.02);
            checks[scan ? 0 : 1] = planner->motionChecks();
            if (scan) {
                EXPECT_EQ(planner->iterations(), 0u);
                EXPECT_GT(planner->stats().scanStates, 0u);
            } else {
                EXPECT_EQ(planner->stats().scanStates, 0u);
            }
        }
        std::printf("key at %.2f rad: %zu motion checks with the turn scan, %zu without\n", turn, checks[0], checks[1]);
        EXPECT_LT(checks[0], checks[1]);
    }
}

TEST(MabRrt, TurnScanTriesRoundAnglesFirst) {
    // turn_scan_round: a keyway at a multiple of pi/12 (here pi/2, 59 plays out) is found by the round pass in
    // far fewer scanned states than by the spacing-by-spacing scan; one at 1.0 rad costs the pass's misses at
    // most (each multiple below the reach, both senses, both pulls) and is found as before.
    const double round = MabRrtParams{}.scanRoundAngle;
    ASSERT_NEAR(round, M_PI / 12.0, 1e-12);
    for (const double turn : {0.5 * M_PI, 1.0}) {
        std::size_t pulls[2] = {0, 0};
        for (const bool on : {true, false}) {
            SCOPED_TRACE("turn " + std::to_string(turn) + (on ? " round first" : " spacing only"));
            test::seed(1540);
            auto p = test::makeKeyInLock(turn);
            MabRrtParams params;
            params.scanRoundAngle = on ? round : 0.0;
            params.tiltScanFirst = 100000;  // this key turns one way only: scanned before the probes
            const auto planner = solvedInIdentityFrame(p, params);
            ASSERT_TRUE(p.pdef->hasExactSolution());
            EXPECT_NEAR(turnOfValidSolution(p), turn, 0.02);
            EXPECT_EQ(planner->iterations(), 0u);
            pulls[on ? 0 : 1] = planner->stats().turnScanPulls;
        }
        std::printf("key at %.2f rad: %zu scanned pulls round first, %zu spacing only\n", turn, pulls[0], pulls[1]);
        if (turn == 1.0) {
            EXPECT_LE(pulls[0], pulls[1] + 4 * static_cast<std::size_t>(std::ceil(0.9 * M_PI / round)));
        } else {
            EXPECT_LT(4 * pulls[0], pulls[1]);
        }
    }
}

TEST(MabRrt, TheRoundPassTurnsToTheMiddleOfItsWindow) {
    // A key free both ways (1 rad under, 1 rad over) whose keyway, +-0.02 rad wide, is centred 0.015 rad past
    // pi/2: the round pass hits pi/2, 0.005 inside the window's edge, before the play is known (its window steps
    // are a quarter of turn_probe_stop, wider than the window). Its edges, bisected within those steps, put the
    // turn within 0.005 rad of the keyway's middle; the hit itself is 0.015 rad off.
    const double turn = 0.5 * M_PI + 0.015;
    test::seed(1545);
    auto p = test::makeKeyInLock(turn, 0.05, 0.02, 10.0, 0.0, 0.0, 1.0, 1.0);
    const auto planner = solvedInIdentityFrame(p, MabRrtParams{});
    ASSERT_TRUE(p.pdef->hasExactSolution());
    EXPECT_EQ(planner->iterations(), 0u);
    EXPECT_LT(planner->stats().turnScanPulls, 40u);  // the round pass (the spacing pass: about 80 plays out)
    EXPECT_NEAR(turnOfValidSolution(p), turn, 0.005);
}

TEST(MabRrt, ATurnNotFreeBothWaysIsScannedAfterTheProbes) {
    // Keys that do not turn freely both ways. At their stop (1.0 rad) the turn probes take the key out, with no
    // scan of the pulls, also for one that turns 0.1 rad the other way (5 plays, less than turn_probe_stop).
    // Turning on 0.8 rad past a keyway at 1.0 rad (not a multiple of turn_probe_stop), the probes miss it and
    // the scan after them (turn_scan_tilt_first = 0) finds it, before any RRT iteration.
    for (const auto& [overturn, underturn] : {std::pair{0.0, 0.0}, std::pair{0.0, 0.1}, std::pair{0.8, 0.0}}) {
        SCOPED_TRACE("overturn " + std::to_string(overturn) + ", underturn " + std::to_string(underturn));
        test::seed(1550);
        auto p = test::makeKeyInLock(1.0, 0.05, 0.02, 10.0, 0.0, 0.0, overturn, underturn);
        MabRrtParams params;
        ASSERT_EQ(params.tiltScanFirst, 0u);
        const auto planner = solvedInIdentityFrame(p, params);
        ASSERT_TRUE(p.pdef->hasExactSolution());
        EXPECT_NEAR(turnOfValidSolution(p), 1.0, 0.02);
        EXPECT_EQ(planner->iterations(), 0u);
        if (overturn == 0.0) {
            EXPECT_EQ(planner->stats().turnScanPulls, 0u);  // solved by the probes: the scan's pulls never ran
        } else {
            EXPECT_GT(planner->stats().turnScanPulls, 0u);
        }
    }
}

TEST(MabRrt, TiltTurnsGoBeforeTheTranslationProbes) {
    // A key that turns one way only, to its stop at 0.8 rad where it pulls out: the scan leaves its axis for
    // later, and with tilt_turns_first the turn about it is probed before the translations from the start.
    std::size_t checks[2] = {0, 0};
    for (const bool first : {true, false}) {
        SCOPED_TRACE(first ? "tilt turns first" : "translations first");
        test::seed(1560);
        auto p = test::makeKeyInLock(0.8, 0.05, 0.02, 10.0, 0.0, 0.0, 0.0, 0.0);
        MabRrtParams params;
        params.tiltTurnsFirst = first;
        const auto planner = solvedInIdentityFrame(p, params);
        ASSERT_TRUE(p.pdef->hasExactSolution());
        EXPECT_NEAR(turnOfValidSolution(p), 0.8, 0.02);
        EXPECT_EQ(planner->iterations(), 0u);
        checks[first ? 0 : 1] = planner->motionChecks();
    }
    std::printf("one-way key: %zu motion checks with the tilt's turns first, %zu after the translations\n", checks[0],
                checks[1]);
    EXPECT_LT(checks[0], checks[1]);
}

TEST(MabRrt, PivotSlidesTurnAKeyWhoseAxisMissesTheRotationCentre) {
    // The key's axis runs 3 mm beside the pose's rotation centre (a part whose box centre is off its axis):
    // a turn about the centre leaves the 0.05 mm keyway at once. A turn probe that slides in translation too
    // (turn_pivot_slides) follows the keyway's walls round the real axis, then pulls: no RRT iteration.
    std::size_t checks[2] = {0, 0};
    bool solved[2] = {false, false};
    for (const unsigned int slides : {4u, 0u}) {
        SCOPED_TRACE("turn_pivot_slides " + std::to_string(slides));
        test::seed(1600);
        auto p = test::makeKeyInLock(0.4, 0.05, 0.02, 10.0, 0.0, 3.0);
        MabRrtParams params;
        params.turnPivotSlides = slides;
        auto planner = makePlanner(p, params);
        planner->setProbeDirections(frameOf(test::identityRotation()));
        solveIterations(*planner, 200);
        const int k = slides > 0 ? 0 : 1;
        solved[k] = p.pdef->hasExactSolution();
        checks[k] = planner->motionChecks();
        if (slides > 0) {
            ASSERT_TRUE(solved[k]);
            EXPECT_EQ(planner->iterations(), 0u);
            const double turned = turnOfValidSolution(p);
            EXPECT_GT(turned, 0.38);
        }
    }
    std::printf("off-axis key: pivot slides %s in %zu motion checks; without: %s in %zu (200 iterations at most)\n",
                solved[0] ? "solved" : "not solved", checks[0], solved[1] ? "solved" : "not solved", checks[1]);
    EXPECT_TRUE(!solved[1] || checks[0] < checks[1]);
}

TEST(MabRrt, RotationParameterLeavesRnPlanningUnchanged) {
    // In R^3 there is no SO(3): rotation on or off, the same seed grows the same tree.
    for (Builder build : {+[] { return test::makeTiltedBore(0.5); }, +[] { return test::makeLPassage(); }}) {
        std::vector<std::vector<double>> trees;
        for (bool rotation : {false, true}) {
            test::seed(88);
            auto p = build();
            MabRrtParams params = withoutAxisProbes();
            params.rotation = rotation;
            params.rotationArm = rotation;
            auto planner = makePlanner(p, params);
            solveIterations(*planner, 1000);
            EXPECT_FALSE(planner->rotationInUse());
            trees.push_back(vertexCoordinates(p, *planner));
        }
        ASSERT_GT(trees[0].size(), 3u);
        EXPECT_EQ(trees[0], trees[1]);
    }
}

}  // namespace
