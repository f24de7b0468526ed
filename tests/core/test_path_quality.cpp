// core/PathQuality: simplification (on the paper's 2-D tunnel, with MAB-RRT's raw path), the clearance
// along a path, and the time-parameterised trajectory export.
#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <sstream>

#include "assets/Environments2D.h"
#include "assets/Scenarios.h"
#include "core/DisassembledGoal.h"
#include "core/Errors.h"
#include "core/MotionValidator.h"
#include "core/PathQuality.h"
#include "core/Problem.h"
#include "planners/MabRrt.h"
#include "tests/core/TestGeometry.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace unbolt {
namespace {

assets::Vec2 xy(const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return {v->values[0], v->values[1]};
}

/// Every segment of the path is free in the world (checked independently of OMPL's motion validator).
void expectFree(const assets::Environment2D& env, const og::PathGeometric& path) {
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        EXPECT_TRUE(env.segmentFree(xy(path.getState(i)), xy(path.getState(i + 1)))) << "segment " << i;
}

/// Plans the tunnel with `planner` (seeded), simplifies the raw path; returns raw and simplified state counts.
std::pair<std::size_t, std::size_t> planAndSimplify(const assets::Environment2D& tunnel, const assets::Problem2D& problem,
                                                    ob::Planner& planner) {
    planner.setProblemDefinition(problem.pdef);
    planner.setup();
    EXPECT_EQ(planner.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    if (!problem.pdef->hasExactSolution()) return {0, 0};
    og::PathGeometric path(*problem.pdef->getSolutionPath()->as<og::PathGeometric>());
    const std::size_t rawStates = path.getStateCount();
    const double rawLength = path.length();
    SimplifyOptions options;
    options.timeLimit = 10.0;
    const SimplifyStats stats = simplifyPath(problem.si, problem.pdef->getGoal(), path, options);
    EXPECT_EQ(stats.stoppedBy, "converged");
    EXPECT_LE(path.length(), rawLength);
    EXPECT_TRUE(problem.si->equalStates(path.getState(0), problem.pdef->getStartState(0)));
    EXPECT_TRUE(problem.pdef->getGoal()->isSatisfied(path.getStates().back()));
    expectFree(tunnel, path);
    return {rawStates, path.getStateCount()};
}

TEST(Simplify, TunnelPathKeepsAtMostAThirdOfTheRawStates) {
    const assets::Environment2D tunnel = assets::makeTunnel(5.0);
    for (std::uint_fast32_t seed : {11u, 12u, 13u}) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        ompl::RNG::setSeed(seed);
        {
            // RRT with a step of a fifth of the tunnel's width: a raw path of many states that wanders.
            const assets::Problem2D problem = assets::makeProblem2D(tunnel);
            og::RRT rrt(problem.si);
            rrt.setRange(1.0);
            const auto [raw, simplified] = planAndSimplify(tunnel, problem, rrt);
            ASSERT_GE(raw, 40u) << "the raw path is short: the test would prove little";
            EXPECT_LE(3 * simplified, raw) << "raw " << raw << " -> " << simplified;
        }
        {
            // MAB-RRT's own raw path is already short (about 5 states): simplified, it never grows.
            const assets::Problem2D problem = assets::makeProblem2D(tunnel);
            planners::MabRrt mab(problem.si);
            const auto [raw, simplified] = planAndSimplify(tunnel, problem, mab);
            EXPECT_LE(simplified, raw);
        }
    }
}

TEST(Simplify, CutsAPathThatOvershootsTheGoal) {
    const assets::Environment2D tunnel = assets::makeTunnel(5.0);  // goal (40, 0), threshold 0.01 x 141.4
    const assets::Problem2D problem = assets::makeProblem2D(tunnel);
    og::PathGeometric path(problem.si);
    ob::ScopedState<ob::RealVectorStateSpace> s(problem.si->getStateSpace());
    for (const auto& p : {assets::Vec2(0, 0), assets::Vec2(30, 0), assets::Vec2(45, 0)}) {
        s[0] = p.x();
        s[1] = p.y();
        path.append(s.get());
    }
    const SimplifyStats stats = simplifyPath(problem.si, problem.pdef->getGoal(), path, {});
    EXPECT_TRUE(stats.truncated);
    ASSERT_GE(path.getStateCount(), 2u);
    const assets::Vec2 end = xy(path.getStates().back());
    EXPECT_TRUE(problem.pdef->getGoal()->isSatisfied(path.getStates().back()));
    // The first goal pose: at most one validity step (1.25) past the goal's boundary at x = 40 - 1.41.
    EXPECT_GE(end.x(), 40.0 - 1.415);
    EXPECT_LE(end.x(), 40.0 - 1.414 + 1.25);
    EXPECT_LT(path.length(), 40.0);
}

/// On built-in scenarios the goal cut skips what the hull penetration rules out: it must still stop at the
/// first goal pose (within one validity step), never beyond, and a straight pull overshooting by 2x is cut.
TEST(Simplify, GoalCutSkipsNoGoalPoseOnBuiltinPulls) {
    for (const char* name : {"socket", "t-bolt", "eye-bolt"}) {
        SCOPED_TRACE(name);
        const auto scenario = assets::makeScenario(name);
        const ExtractionProblem problem = makeProblem(scenario.scene);
        const auto goal = problem.pdef->getGoal();
        ASSERT_NE(dynamic_cast<const DisassembledGoal*>(goal.get()), nullptr);
        // The reference path's straight pulls, its last pose pushed twice as far out.
        std::vector<Pose> poses;
        for (const auto& t : scenario.referencePath) {
            poses.emplace_back();
            poses.back().translation = t;
        }
        ASSERT_GE(poses.size(), 2u);
        poses.back().translation += poses.back().translation - poses[poses.size() - 2].translation;
        og::PathGeometric path(problem.si);
        ob::State* st = problem.si->allocState();
        for (const Pose& p : poses) {
            problem.setState(st, p);
            path.append(st);
        }
        problem.si->freeState(st);
        const SimplifyStats stats = simplifyPath(problem.si, goal, path, {});
        EXPECT_TRUE(stats.truncated);
        ASSERT_GE(path.getStateCount(), 2u);
        ASSERT_TRUE(goal->isSatisfied(path.getStates().back()));
        // Densely along the kept path, up to two validity steps before its end: no pose in the goal.
        const auto& space = problem.si->getStateSpace();
        const std::size_t last = path.getStateCount() - 2;
        const double stepShare = 1.0 / std::max(1u, space->validSegmentCount(path.getState(last), path.getState(last + 1)));
        ob::State* probe = problem.si->allocState();
        int inGoal = 0;
        for (std::size_t i = 0; i <= last; ++i)
            for (int k = 0; k < 400; ++k) {
                const double u = k / 400.0;
                if (i == last && u >= 1.0 - 2.0 * stepShare) break;
                space->interpolate(path.getState(i), path.getState(i + 1), u, probe);
                inGoal += goal->isSatisfied(probe);
            }
        problem.si->freeState(probe);
        EXPECT_EQ(inGoal, 0);
    }
}

/// Four states zigzagging through the tunnel of makeTunnel(5): the straight line (0,0)-(40,0) shortcuts them.
og::PathGeometric zigzagThroughTheTunnel(const assets::Problem2D& problem) {
    og::PathGeometric path(problem.si);
    ob::ScopedState<ob::RealVectorStateSpace> s(problem.si->getStateSpace());
    for (const auto& p : {assets::Vec2(0, 0), assets::Vec2(10, 1), assets::Vec2(20, -1), assets::Vec2(40, 0)}) {
        s[0] = p.x();
        s[1] = p.y();
        path.append(s.get());
    }
    return path;
}

TEST(Simplify, ZeroBudgetRefusesEveryShortcut) {
    const assets::Environment2D tunnel = assets::makeTunnel(5.0);
    const assets::Problem2D problem = assets::makeProblem2D(tunnel);
    og::PathGeometric path = zigzagThroughTheTunnel(problem);
    SimplifyOptions options;
    options.timeLimit = 0.0;
    const SimplifyStats stats = simplifyPath(problem.si, problem.pdef->getGoal(), path, options);
    EXPECT_EQ(stats.stoppedBy, "time");
    EXPECT_EQ(path.getStateCount(), 4u);
    options.timeLimit = 10.0;
    options.stop = [] { return true; };  // e.g. a spent collision-check budget
    EXPECT_EQ(simplifyPath(problem.si, problem.pdef->getGoal(), path, options).stoppedBy, "budget");
    EXPECT_EQ(path.getStateCount(), 4u);
    options.stop = nullptr;
    EXPECT_EQ(simplifyPath(problem.si, problem.pdef->getGoal(), path, options).stoppedBy, "converged");
    EXPECT_EQ(path.getStateCount(), 2u) << "the straight line (0,0)-(40,0) runs inside the tunnel";
}

/// Refuses every motion, and counts them.
class RefusingValidator : public ob::MotionValidator {
public:
    using ob::MotionValidator::MotionValidator;
    bool checkMotion(const ob::State*, const ob::State*) const override { return ++calls_, false; }
    bool checkMotion(const ob::State* s1, const ob::State*, std::pair<ob::State*, double>& last) const override {
        if (last.first) si_->copyState(last.first, s1);
        last.second = 0.0;
        return ++calls_, false;
    }
    mutable int calls_ = 0;
};

TEST(Simplify, EveryShortcutIsCheckedByTheGivenValidator) {
    // OMPL's passes check motions with the path's own space information: the option must still be what decides.
    const assets::Environment2D tunnel = assets::makeTunnel(5.0);
    const assets::Problem2D problem = assets::makeProblem2D(tunnel);
    og::PathGeometric path = zigzagThroughTheTunnel(problem);
    og::PathGeometric copy(path);
    auto refusing = std::make_shared<RefusingValidator>(problem.si);
    SimplifyOptions options;
    options.validator = refusing;
    simplifyPath(problem.si, nullptr, path, options);
    EXPECT_GT(refusing->calls_, 0);
    EXPECT_EQ(path.getStateCount(), 4u);
    EXPECT_EQ(path.getSpaceInformation(), problem.si);  // the caller's path, on its own space
    simplifyPath(problem.si, nullptr, copy, {});
    EXPECT_EQ(copy.getStateCount(), 2u) << "without it, the straight line (0,0)-(40,0) is taken";
}

// A unit cube moving along x beside a fixed cube whose near face is at x = 2.
ExtractionProblem cubeProblem() {
    auto scene = test::twoPartScene(test::boxPart("moving", {0, 0, 0}, {1, 1, 1}),
                                    test::boxPart("fixed", {2, 0, 0}, {3, 1, 1}));
    ProblemOptions options;
    options.penetrationTolerance = 1e-3;
    return makeProblem(scene, options);
}

TEST(Clearance, SmallestGapAlongThePathAndWhereItIs) {
    const ExtractionProblem problem = cubeProblem();
    const std::vector<Pose> path = {test::at(0, 0, 0), test::at(0.6, 0, 0), test::at(0.2, 0, 0)};
    const ClearanceResult c = minimumClearance(problem, path, 0.05, 2.0);
    EXPECT_FALSE(c.bounded);
    EXPECT_NEAR(c.minimum, 0.4, 1e-6);
    EXPECT_EQ(c.segment, 0u);
    EXPECT_NEAR(c.t, 1.0, 1e-12);
    EXPECT_NEAR(c.pose.translation.x(), 0.6, 1e-12);
    EXPECT_GE(c.posesSampled, 1u + 12u + 8u);  // 0.6 / 0.05 and 0.4 / 0.05 sub-steps
    // Nothing within the search radius: the radius is reported, as a lower bound.
    const ClearanceResult far = minimumClearance(problem, {test::at(-5, 0, 0), test::at(-4, 0, 0)}, 0.05, 0.5);
    EXPECT_TRUE(far.bounded);
    EXPECT_DOUBLE_EQ(far.minimum, 0.5);
}

TEST(Simplify, TheBudgetAlsoCutsAMotionShortMidway) {
    // One shortcut can be a long motion (across a helix, on a big mesh): the budget is polled inside it too,
    // not only between motions, and the problem's validator is left without a stop afterwards.
    ProblemOptions po;
    po.penetrationTolerance = 1e-3;
    Part slab = test::boxPart("floor", {-10, -10, -2}, {10, 10, -1});  // and a ceiling: the bounds hold the start
    const Part ceiling = test::boxPart("ceiling", {-10, -10, 5}, {10, 10, 6});
    slab.mesh.append(ceiling.mesh);
    slab.pieces.push_back(ceiling.pieces.front());
    const ExtractionProblem problem =
        makeProblem(test::twoPartScene(test::boxPart("moving", {0, 0, 0}, {1, 1, 1}), slab), po);
    og::PathGeometric path(problem.si);
    for (const Pose& p : {test::at(0, 0, 0), test::at(-0.5, 2.5, 0), test::at(0, 5, 0)}) {
        ob::State* s = problem.si->allocState();
        problem.setState(s, p);
        path.append(s);
        problem.si->freeState(s);
    }
    ASSERT_GE(problem.validator->displacementBound(path.getState(0), path.getState(2)), 4 * problem.validator->maxStep());
    const std::size_t stopped0 = problem.validator->stoppedMotions();
    int polls = 0;
    SimplifyOptions options;
    options.timeLimit = 100.0;
    options.stop = [&polls] { return ++polls > 3; };  // spent a few polls into the first shortcut's walk
    const SimplifyStats stats = simplifyPath(problem.si, nullptr, path, options);
    EXPECT_EQ(stats.stoppedBy, "budget");
    const std::size_t stopped = problem.validator->stoppedMotions();
    EXPECT_GT(stopped, stopped0);  // cut inside the walk (refusing between motions never reaches the validator)
    EXPECT_EQ(path.getStateCount(), 3u);
    EXPECT_TRUE(problem.si->checkMotion(path.getState(0), path.getState(2)));  // no stop left behind
    EXPECT_EQ(problem.validator->stoppedMotions(), stopped);
}

TEST(Simplify, TheShortcutValidatorKeepsShortcutsOffTheWalls) {
    // A path around the fixed cube's corner whose shortcut would pass half a tolerance inside its face: the
    // problem's own validator takes it, the shortcut validator (kShortcutDepthShare) does not.
    const ExtractionProblem problem = cubeProblem();
    const double tol = problem.tolerance, graze = 1.0 + 0.5 * tol;  // the moving cube's face at x = 2 + tol / 2
    const std::vector<Pose> raw = {test::at(graze, -1.2, 0), test::at(0.5, 0, 0), test::at(graze, 1.2, 0)};
    const auto simplified = [&](const SimplifyOptions& options) {
        og::PathGeometric path(problem.si);
        for (const Pose& p : raw) {
            ob::State* st = problem.si->allocState();
            problem.setState(st, p);
            EXPECT_TRUE(problem.si->satisfiesBounds(st));
            path.append(st);
            problem.si->freeState(st);
        }
        simplifyPath(problem.si, nullptr, path, options);
        std::vector<Pose> poses;
        for (const ob::State* st : path.getStates()) poses.push_back(problem.poseOf(st));
        return minimumClearance(problem, poses, 0.01, 1.0).minimum;
    };
    ASSERT_GT(minimumClearance(problem, raw, 0.01, 1.0).minimum, 0.0);
    EXPECT_LT(simplified({}), -0.25 * tol);  // the grazing shortcut, within the tolerance
    SimplifyOptions strict;
    strict.validator = shortcutValidator(problem);
    EXPECT_GE(simplified(strict), -kShortcutDepthShare * tol);
}

std::vector<std::vector<double>> parseCsv(const std::string& text, std::string& header) {
    std::istringstream in(text);
    std::getline(in, header);
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::istringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

TEST(Trajectory, ConstantSpeedDensifiedRowsWithTheSegmentVelocity) {
    const std::vector<Pose> path = {test::at(0, 0, 0), test::at(10, 0, 0), test::at(10, 5, 0)};
    std::string header;
    const auto rows = parseCsv(trajectoryCsv(path, false, 1.0, 2.0, 1.0), header);
    EXPECT_EQ(header, "t,x,y,z,vx,vy,vz");
    ASSERT_EQ(rows.size(), 10u + 5u + 1u);
    for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
        const Eigen::Vector3d a(rows[i][1], rows[i][2], rows[i][3]), b(rows[i + 1][1], rows[i + 1][2], rows[i + 1][3]);
        EXPECT_LE((b - a).norm(), 1.0 + 1e-12) << "row " << i;
        EXPECT_GT(rows[i + 1][0], rows[i][0]);
        // Position advances by velocity x time.
        const Eigen::Vector3d v(rows[i][4], rows[i][5], rows[i][6]);
        EXPECT_NEAR((a + v * (rows[i + 1][0] - rows[i][0]) - b).norm(), 0.0, 1e-9) << "row " << i;
        EXPECT_NEAR(v.norm(), 2.0, 1e-12);
    }
    EXPECT_NEAR(rows.back()[0], 7.5, 1e-9);  // 15 units at 2 units/s
    EXPECT_EQ(rows.back()[4], 0.0);
    EXPECT_NEAR(rows[10][2], 0.0, 1e-12);  // the corner (10, 0) is a row
    EXPECT_NEAR(rows[10][1], 10.0, 1e-12);
}

TEST(Trajectory, RotationSpeedCountsThePartsRadius) {
    Pose turned;
    turned.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
    std::string header;
    const auto rows = parseCsv(trajectoryCsv({Pose{}, turned}, true, 2.0, 1.0, 0.1), header);
    EXPECT_EQ(header, "t,x,y,z,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz");
    ASSERT_GE(rows.size(), 3u);
    EXPECT_NEAR(rows.back()[0], M_PI, 1e-9);  // a point at radius 2 travels pi at 1 unit/s
    EXPECT_NEAR(rows[0][13], 0.5, 1e-9);      // +z at (pi/2) / pi rad/s
    EXPECT_NEAR(rows[0][11], 0.0, 1e-9);
    EXPECT_NEAR(rows.back()[6], turned.rotation.z(), 1e-9);
    EXPECT_THROW(trajectoryCsv({Pose{}, turned}, true, 2.0, 0.0, 0.1), InputError);
    EXPECT_THROW(trajectoryCsv({Pose{}, turned}, true, 2.0, 1.0, -1.0), InputError);
}

}  // namespace
}  // namespace unbolt
