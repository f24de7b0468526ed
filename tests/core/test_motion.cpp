// The motion validator against brute force: every pose of an accepted motion (not only the checked ones) is
// within the tolerance, sliding in contact goes in long steps, a blocked motion's last valid pose is at the
// contact, and a path of accepted motions passes checkPath.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <random>

#include "core/CollisionChecker.h"
#include "core/MotionValidator.h"
#include "core/PathCheck.h"
#include "core/Problem.h"
#include "tests/core/TestGeometry.h"

using namespace unbolt;
using unbolt::test::at;
using unbolt::test::boxPart;
using unbolt::test::twoPartScene;

namespace {

constexpr double kTol = 0.01;

/// Deepest penetration over poses sampled along a -> b so that no point moves more than `step` between two.
double bruteMaxDepth(const ExtractionProblem& p, const Pose& a, const Pose& b, double step) {
    const double bound = pointTravel(a, b, p.scene->movingRadius());
    const int n = std::max(1, static_cast<int>(std::ceil(bound / step)));
    double deepest = 0.0;
    for (int k = 0; k <= n; ++k) deepest = std::max(deepest, p.checker->penetrationDepth(interpolate(a, b, double(k) / n)));
    return deepest;
}

/// checkMotion with lastValid: {valid, last valid pose}.
std::pair<bool, Pose> check(const ExtractionProblem& p, const Pose& a, const Pose& b) {
    ompl::base::ScopedState<> s1(p.si), s2(p.si), last(p.si);
    p.setState(s1.get(), a);
    p.setState(s2.get(), b);
    std::pair<ompl::base::State*, double> lastValid{last.get(), 0.0};
    const bool ok = p.si->checkMotion(s1.get(), s2.get(), lastValid);
    return {ok, ok ? b : p.poseOf(last.get())};
}

/// A thin fin: one triangle in the plane x = x0, its top edge at z = top (a flat surface piece).
Part finPart(double x0, double top) {
    Part fin;
    fin.name = "fin";
    fin.source = "test";
    const Eigen::Vector3d a(x0, -3, top), b(x0, 3, top), c(x0, 0, -5);
    fin.mesh.vertices = {a, b, c};
    fin.mesh.triangles = {{0, 1, 2}};
    fin.pieces.push_back(ConvexPiece::fromTriangle(a, b, c));
    return fin;
}

ProblemOptions withTolerance(bool rotation) {
    ProblemOptions o;
    o.rotation = rotation;
    o.penetrationTolerance = kTol;
    return o;
}

}  // namespace

TEST(ContactTravel, BoundsEachPairByItsClosingRateInWorldCoordinates) {
    // A 2 x 0.4 x 0.4 bar turned 90 degrees about z (so it is 0.4 wide in x) beside a wall at x = 1.5.
    auto scene = twoPartScene(boxPart("bar", {-1, -0.2, -0.2}, {1, 0.2, 0.2}), boxPart("wall", {1.5, -5, -5}, {3, 5, 5}));
    CollisionChecker checker(scene, kTol);
    const double limit = 0.5 * kTol, radius = 10.0;
    Pose turned;
    turned.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
    // Towards the wall: the gap 1.3 plus the limit (the pair's normal is -x in the world, whatever the turn).
    EXPECT_NEAR(checker.contactTravel(turned, {1, 0, 0}, 0.0, radius, limit), 1.3 + limit, 1e-9);
    EXPECT_NEAR(checker.contactTravel(turned, {2, 0, 0}, 0.0, radius, limit), (1.3 + limit) / 2, 1e-9);
    // Away from it or along it: nothing limits the motion within the search radius.
    EXPECT_NEAR(checker.contactTravel(turned, {-1, 0, 0}, 0.0, radius, limit), radius + limit, 1e-9);
    EXPECT_NEAR(checker.contactTravel(turned, {0, 1, 0}, 0.0, radius, limit), radius + limit, 1e-9);
    // In tolerated contact (0.3 tol deep): into the wall only what is left to the limit, along it no limit.
    turned.translation = {1.3 + 0.3 * kTol, 0, 0};
    EXPECT_NEAR(checker.contactTravel(turned, {1, 0, 0}, 0.0, radius, limit), 0.2 * kTol, 1e-9);
    EXPECT_NEAR(checker.contactTravel(turned, {0, 0, 1}, 0.0, radius, limit), radius + limit, 1e-9);
    // A turn closes at most at spin x the piece's radius (the bar's half diagonal).
    const double r = std::sqrt(1 + 0.04 + 0.04);
    EXPECT_NEAR(checker.contactTravel(turned, {0, 0, 0}, 1.0, radius, limit), 0.2 * kTol / r, 1e-9);
    // Deeper than the tolerance: minus the depth.
    turned.translation = {1.3 + 2 * kTol, 0, 0};
    EXPECT_NEAR(checker.contactTravel(turned, {0, 1, 0}, 0.0, radius, limit), -2 * kTol, 1e-9);
}

TEST(MotionValidator, RejectsAMotionThatClipsAFinBetweenTwoValidPoses) {
    // A box 2.8 tol wide in x slides over a fin that stands 2 tol into it: both ends 0.9 tol deep, 1.4 tol
    // deep halfway (one tolerance of travel apart: a walk stepping one tolerance in contact would miss the fin).
    const double x0 = 0.5;
    auto scene = twoPartScene(boxPart("box", {0, -1, 0}, {2.8 * kTol, 1, 1}), finPart(x0, 2 * kTol));
    const ExtractionProblem p = makeProblem(scene, withTolerance(false));
    const Pose a = at(x0 - 2.8 * kTol + 0.9 * kTol, 0, 0), b = at(x0 - 0.9 * kTol, 0, 0);
    ASSERT_NEAR(p.checker->penetrationDepth(a), 0.9 * kTol, 1e-9);
    ASSERT_NEAR(p.checker->penetrationDepth(b), 0.9 * kTol, 1e-9);
    ASSERT_NEAR(p.checker->penetrationDepth(interpolate(a, b, 0.5)), 1.4 * kTol, 1e-9);
    const auto [ok, last] = check(p, a, b);
    EXPECT_FALSE(ok);
    EXPECT_LE(bruteMaxDepth(p, a, last, 0.01 * kTol), kTol);
    // The fine re-validation of the path says the same.
    EXPECT_FALSE(checkPath(p, {a, b}, 0.05 * kTol).valid);
}

TEST(MotionValidator, AStopCutsAMotionOfSeveralStepsShortButNotItsFirstStep) {
    // A cube 0.4 from a wall, moving along it: a long motion takes several steps (each at most the motion step), one of
    // two tolerances a single step (the first step's search reaches 4 tolerances). With the stop already true the long
    // one is cut short at its second step (invalid, counted), the short one is still judged (the planner has just
    // decided to check it).
    auto scene = twoPartScene(boxPart("cube", {0, 0, 0}, {1, 1, 1}), boxPart("wall", {50, -5, -5}, {60, 5, 5}));
    const ExtractionProblem p = makeProblem(scene, withTolerance(false));
    const double step = p.validator->maxStep();
    ASSERT_GT(step, 0.0);
    // (Displacements stay within the translation bounds: the cube's box within half its size of the wall's.)
    const Pose a = at(48.6, 0, -3), far = at(48.6, 0, -3 + 5 * step), near = at(48.6, 0, -3 + 2 * kTol);
    ASSERT_TRUE(check(p, a, far).first);
    int polls = 0;
    p.setStop([&polls] { return ++polls > 0; });
    const auto before = p.validator->stoppedMotions();
    const auto [ok, last] = check(p, a, far);
    EXPECT_FALSE(ok);
    EXPECT_EQ(p.validator->stoppedMotions(), before + 1);
    EXPECT_EQ(polls, 1);
    EXPECT_NEAR(last.translation.z(), -3.0, 1e-12);  // the stopped walk keeps the last pose it checked: the start
    EXPECT_TRUE(check(p, a, near).first);
    EXPECT_EQ(p.validator->stoppedMotions(), before + 1);
    p.setStop({});
    EXPECT_TRUE(check(p, a, far).first);
}

TEST(MotionValidator, SlidesAlongAFaceInLongSteps) {
    // A box resting 0.5 tol deep on a plate slides 100 tolerances along it: a handful of queries.
    auto scene = twoPartScene(boxPart("box", {0, 0, 0}, {1, 1, 1}), boxPart("plate", {-5, -5, -1}, {5, 5, 0}));
    const ExtractionProblem p = makeProblem(scene, withTolerance(false));
    const Pose a = at(0, 0, -0.5 * kTol), b = at(100 * kTol, 0, -0.5 * kTol);
    const auto before = p.checker->queryCount();
    EXPECT_TRUE(check(p, a, b).first);
    EXPECT_LE(p.checker->queryCount() - before, 10u);
    // Sinking while sliding is refused where the depth would pass the limit, not one tolerance later.
    const Pose sink = at(100 * kTol, 0, -2.5 * kTol);
    const auto [ok, last] = check(p, a, sink);
    EXPECT_FALSE(ok);
    EXPECT_GT(-last.translation.z(), (1 - 2e-3) * kTol);  // the depth limit along the motion
    EXPECT_LE(-last.translation.z(), kTol);
}

TEST(MotionValidator, LastValidPoseOfAHeadOnMotionIsAtTheContact) {
    // A unit cube moves 1 unit into a wall 0.5 away: it stops within a small fraction of the tolerance of the
    // first pose deeper than the tolerance (x = 0.5 + tol), on the valid side.
    auto scene = twoPartScene(boxPart("cube", {0, 0, 0}, {1, 1, 1}), boxPart("wall", {1.5, -5, -5}, {3, 5, 5}));
    const ExtractionProblem p = makeProblem(scene, withTolerance(false));
    const auto [ok, last] = check(p, at(0, 0, 0), at(1, 0.3, 0));
    EXPECT_FALSE(ok);
    const double firstInvalid = 0.5 + kTol;
    EXPECT_LE(last.translation.x(), firstInvalid);
    EXPECT_GT(last.translation.x(), firstInvalid - 2e-3 * kTol);
}

namespace {

/// Seeded random motions among a few boxes and two fins, the start in tolerated contact about half the time;
/// every accepted motion and every motion's valid part is within the tolerance at every brute-force pose, the
/// valid part is itself accepted, and a path of accepted motions passes checkPath (default and fine steps).
void checkAgainstBruteForce(bool rotation, unsigned seed) {
    Part fixed = boxPart("plate", {-2, -2, -1}, {2, 2, 0});
    for (const auto& piece : boxPart("post", {0.2, -0.2, 0}, {0.5, 0.2, 0.5}).pieces) fixed.pieces.push_back(piece);
    for (const auto& piece : finPart(-0.3, 2 * kTol).pieces) fixed.pieces.push_back(piece);
    for (const auto& piece : finPart(-0.6, 0.8 * kTol).pieces) fixed.pieces.push_back(piece);
    // The block is 2.8 tol thin in x, so crossing a fin clips it only over a short stretch.
    auto scene = twoPartScene(boxPart("block", {-1.4 * kTol, -0.1, 0}, {1.4 * kTol, 0.1, 0.2}), fixed);
    const ExtractionProblem p = makeProblem(scene, withTolerance(rotation));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int accepted = 0, rejected = 0;
    const double near[] = {-0.3, -0.6, 0.2 - 1.4 * kTol, 0.5 + 1.4 * kTol};  // the fins, the post's faces
    for (int i = 0; i < 120; ++i) {
        // Half the time the block starts 0.5-1 tol into a fin or the post and moves on across it.
        const double push = i % 2 ? (0.75 + 0.25 * u(rng)) * kTol : 4 * kTol * u(rng);
        const double x = near[i % 4] - 1.4 * kTol + push;
        Pose a = at(x, 0.5 * u(rng), -kTol * 0.5 * (1 + u(rng)));
        Pose b = at(x + (i % 2 ? 4.5 + 3.5 * u(rng) : 8 * u(rng)) * kTol, a.translation.y() + 0.05 * u(rng),
                    a.translation.z() + (i % 3 ? 0.0 : 0.5 * kTol * u(rng)));
        if (rotation) {
            a.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d::UnitZ()));
            b.rotation = a.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * u(rng), Eigen::Vector3d(u(rng), u(rng), 3).normalized()));
        }
        if (!p.checker->isValid(a)) continue;
        const auto [ok, last] = check(p, a, b);
        (ok ? accepted : rejected)++;
        EXPECT_LE(bruteMaxDepth(p, a, last, 0.05 * kTol), kTol) << "seed " << seed << " motion " << i;
        // The motion to its own last valid pose is valid (planners add that pose and re-check the edge).
        if (!ok) {
            EXPECT_TRUE(check(p, a, last).first) << "motion " << i;
        }
        if (ok) {
            EXPECT_TRUE(checkPath(p, {a, b}).valid) << "motion " << i;
            EXPECT_TRUE(checkPath(p, {a, b}, 0.1 * kTol).valid) << "motion " << i;
        }
    }
    EXPECT_GT(accepted, 5);  // both outcomes occur, so the comparison means something
    EXPECT_GT(rejected, 5);
}

}  // namespace

TEST(MotionValidator, TranslationsAgreeWithBruteForce) { checkAgainstBruteForce(false, 14); }

TEST(MotionValidator, MotionsWithATurnAgreeWithBruteForce) { checkAgainstBruteForce(true, 41); }

TEST(ProblemSummary, SaysWhereTheMotionStepComesFrom) {
    const auto summaryOf = [](std::shared_ptr<Scene> scene) {
        return describe(makeProblem(scene, withTolerance(false)));
    };
    // Two boxes: half the thinner one (the 0.5-thick box), as the summary says.
    const std::string boxes =
        summaryOf(twoPartScene(boxPart("box", {0, 0, 0.5}, {1, 1, 1}), boxPart("plate", {-5, -5, -1}, {5, 5, 0})));
    EXPECT_NE(boxes.find("motion step  0.25 mm (half the thinnest solid piece;"), std::string::npos) << boxes;
    // Two triangles (surface pieces only): no solid piece to halve.
    const std::string fins = summaryOf(twoPartScene(finPart(0.0, 1.0), finPart(5.0, 1.0)));
    EXPECT_NE(fins.find("(1e-2 L: no solid piece;"), std::string::npos) << fins;
    // A sliver far thinner than 1e-4 L: the step is floored, not half of it.
    const std::string sliver = summaryOf(
        twoPartScene(boxPart("sliver", {0, 0, 0.5}, {1, 1, 0.5 + 1e-7}), boxPart("plate", {-5, -5, -1}, {5, 5, 0})));
    EXPECT_NE(sliver.find("(floored: the thinnest solid piece is thinner;"), std::string::npos) << sliver;
}
