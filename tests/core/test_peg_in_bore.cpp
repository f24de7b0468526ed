#include <gtest/gtest.h>

#include "assets/PegInBore.h"
#include "core/Problem.h"

using namespace unbolt;

namespace {
// Centred, offset 0.04 mm (inside the 0.05 clearance) and offset 0.06 mm (beyond it) along x and y.
void expectPassage(double unit) {
    assets::PegInBoreOptions o;
    o.unit = unit;
    o.clearance = 0.05;
    ExtractionProblem p = makeProblem(assets::makePegInBore(o));
    ASSERT_EQ(p.startStatus, StartStatus::Valid) << describe(p);
    auto at = [unit](double x, double y, double z) {
        Pose pose;
        pose.translation = Eigen::Vector3d(x, y, z) * unit;
        return pose;
    };
    EXPECT_TRUE(p.checker->isValid(at(0, 0, 0)));
    EXPECT_TRUE(p.checker->isValid(at(0, 0, 10)));   // slides along the bore
    EXPECT_TRUE(p.checker->isValid(at(0.04, 0, 5)));  // within the clearance
    EXPECT_FALSE(p.checker->isValid(at(0.06, 0, 0)));
    EXPECT_FALSE(p.checker->isValid(at(0, -0.06, 12)));
    EXPECT_FALSE(p.checker->isValid(at(-0.06, 0, -3)));
}
}  // namespace

TEST(PegInBore, FiftyMicronClearanceInMillimetres) { expectPassage(1.0); }
TEST(PegInBore, FiftyMicronClearanceInMetres) { expectPassage(1e-3); }

TEST(PegInBore, MillimetreAndMetreScenesMakeTheSameDecisions) {
    assets::PegInBoreOptions mm, m;
    m.unit = 1e-3;
    ExtractionProblem a = makeProblem(assets::makePegInBore(mm));
    ExtractionProblem b = makeProblem(assets::makePegInBore(m));
    EXPECT_NEAR(b.scale, a.scale * 1e-3, 1e-12);
    EXPECT_NEAR(b.tolerance, a.tolerance * 1e-3, 1e-15);
    EXPECT_NEAR(b.motionStep, a.motionStep * 1e-3, 1e-15);
    for (int i = 0; i < 200; ++i) {
        const double x = 0.002 * (i % 50 - 25), z = 0.3 * (i / 50);  // offsets from -0.05 to +0.048 mm
        Pose pa, pb;
        pa.translation = {x, 0.0, z};
        pb.translation = pa.translation * 1e-3;
        EXPECT_EQ(a.checker->isValid(pa), b.checker->isValid(pb)) << "x=" << x << " z=" << z;
    }
}
