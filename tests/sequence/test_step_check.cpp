// The verdict on one step over the parts near its path: it decides as the check over every present part does,
// over a few parts, and a path that sweeps through a far part is still refused.
#include <gtest/gtest.h>

#include "assets/Assemblies.h"
#include "core/PathCheck.h"
#include "sequence/Candidate.h"
#include "sequence/StepCheck.h"

namespace {

using namespace unbolt;

struct Tower {
    sequence::MultiPartAssembly assembly;
    std::size_t top = 0;
    std::vector<std::size_t> others;
    std::vector<Pose> pull;  ///< the reference pull of the top block
};

Tower tower(int n) {
    const assets::MultiPartScenario s = assets::makeAssembly("tower-" + std::to_string(n));
    Tower t{sequence::prepareAssembly(s.scene), 0, {}, s.reference.front().path};
    for (std::size_t i = 0; i < t.assembly.size(); ++i)
        if (t.assembly.name(i) == s.reference.front().part) t.top = i;
    for (std::size_t i = 0; i < t.assembly.size(); ++i)
        if (i != t.top) t.others.push_back(i);
    return t;
}

TEST(StepCheck, ThePullOfTheTopBlockIsDecidedOverItsNeighboursAsOverEveryPart) {
    const Tower t = tower(12);
    const sequence::StepVerdict local = sequence::checkStepPath(t.assembly, t.top, t.others, t.pull);
    EXPECT_TRUE(local.local);
    EXPECT_LT(local.partsChecked, 4u);  // the block below it, not the eleven present
    const ExtractionProblem all = sequence::stepProblem(t.assembly, t.top, t.others);
    const PathCheckResult pieces = checkPath(all, t.pull), triangles = checkPathOnTriangles(all, t.pull);
    ASSERT_TRUE(pieces.valid && pieces.endsInGoal && triangles.valid && triangles.endsInGoal);
    EXPECT_TRUE(local.pieces.valid && local.pieces.endsInGoal);
    EXPECT_TRUE(local.triangles.valid && local.triangles.endsInGoal);
}

TEST(StepCheck, APathDownThroughTheTowerMeetsTheFarBlocks) {
    const Tower t = tower(12);
    // Down through every block below, then out sideways far past the tower: the swept box reaches them all.
    const Aabb& box = t.assembly.boxes.at(t.top);
    Pose down, out;
    down.translation = Eigen::Vector3d(0, 0, -0.8 * t.assembly.scale);
    out.translation = down.translation + Eigen::Vector3d(3 * t.assembly.scale + box.size().x(), 0, 0);
    const sequence::StepVerdict v = sequence::checkStepPath(t.assembly, t.top, t.others, {Pose{}, down, out});
    EXPECT_FALSE(v.pieces.valid);
    EXPECT_FALSE(v.triangles.valid);
    EXPECT_GT(v.partsChecked, 6u);
}

TEST(StepCheck, APullThatEndsInsideTheBoxOfThePartsIsJudgedOverEveryPart) {
    const Tower t = tower(6);
    std::vector<Pose> shortPull = t.pull;
    shortPull.back().translation *= 1e-3;  // hardly moved: still inside the tower's box
    const sequence::StepVerdict v = sequence::checkStepPath(t.assembly, t.top, t.others, shortPull);
    EXPECT_FALSE(v.local);
    EXPECT_EQ(t.others.size(), v.partsChecked);
    EXPECT_FALSE(v.pieces.endsInGoal);
}

TEST(StepCheck, TheWalkEndsWhereThePartLeavesTheLastBoxItMeets) {
    const Tower t = tower(6);
    std::vector<Pose> longer = t.pull;
    longer.back().translation *= 10;  // far on past every part: nothing more to prove there
    const sequence::StepVerdict plain = sequence::checkStepPath(t.assembly, t.top, t.others, t.pull);
    const sequence::StepVerdict far = sequence::checkStepPath(t.assembly, t.top, t.others, longer);
    ASSERT_TRUE(plain.triangles.valid && far.triangles.valid && far.triangles.endsInGoal && far.pieces.endsInGoal);
    EXPECT_EQ(plain.triangles.posesChecked, far.triangles.posesChecked);
    EXPECT_EQ(plain.pieces.posesChecked, far.pieces.posesChecked);
    // The whole of it over every part walks the tail too.
    const ExtractionProblem all = sequence::stepProblem(t.assembly, t.top, t.others);
    EXPECT_GT(checkPathOnTriangles(all, longer).posesChecked, far.triangles.posesChecked);
}

TEST(StepCheck, TheSweptBoxHoldsThePartAlongATurningPath) {
    const Tower t = tower(3);
    Pose turned;
    turned.translation = Eigen::Vector3d(5, 0, 0);
    turned.rotation = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ());
    const Aabb swept = sequence::sweptBox(t.assembly.boxes.at(t.top), t.assembly.centers.at(t.top),
                                          t.assembly.radii.at(t.top), {Pose{}, turned});
    const Eigen::Vector3d& c = t.assembly.centers.at(t.top);
    for (const Eigen::Vector3d& v : t.assembly.scene->parts.at(t.top).mesh.vertices)
        for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
            const Pose p = interpolate(Pose{}, turned, s);
            const Eigen::Vector3d x = p.rotation * (v - c) + c + p.translation;
            EXPECT_TRUE((x.array() >= swept.min.array() - 1e-9).all() && (x.array() <= swept.max.array() + 1e-9).all());
        }
}

}  // namespace
