// Reading saved paths: every bad input is an InputError naming the line.
#include <gtest/gtest.h>

#include "assets/PegInBore.h"
#include "core/Errors.h"
#include "sim/PathFile.h"

using namespace unbolt;
using namespace unbolt::sim;

namespace {
ExtractionProblem peg(bool rotation = false) {
    assets::PegInBoreOptions o;
    o.clearance = 0.5;
    o.boreLength = 10.0;
    ProblemOptions po;
    po.rotation = rotation;
    return makeProblem(assets::makePegInBore(o), po);
}
std::string errorOf(const std::string& text, const ExtractionProblem& p) {
    try {
        parsePathCsv(text, "path.csv", p);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST(PathFile, ReadsWhatPlanWrites) {
    ExtractionProblem p = peg();
    const auto path = parsePathCsv("x,y,z\n0,0,0\n0,0,1.5\n\n0,0.25,20\n", "path.csv", p);
    ASSERT_EQ(path.size(), 3u);
    EXPECT_DOUBLE_EQ(path[2].translation.y(), 0.25);
    ExtractionProblem q = peg(true);
    const auto se3 = parsePathCsv("x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1\n0,0,2,0,0,0.70710678,0.70710678\n", "p", q);
    ASSERT_EQ(se3.size(), 2u);
    EXPECT_NEAR(se3[1].rotation.norm(), 1.0, 1e-12);
}

TEST(PathFile, FormatThenParseGivesTheSamePosesExactly) {
    for (bool rotation : {false, true}) {
        ExtractionProblem p = peg(rotation);
        std::vector<Pose> path(3);
        path[1].translation = {0.1234567890123, -0.2, 3.0 / 7.0};
        path[2].translation = {0, 0, 20};
        if (rotation) path[2].rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
        const std::string text = formatPathCsv(path, rotation);
        EXPECT_EQ(text.substr(0, text.find('\n')), rotation ? "x,y,z,qx,qy,qz,qw" : "x,y,z");
        const auto back = parsePathCsv(text, "path.csv", p);
        ASSERT_EQ(back.size(), path.size());
        for (std::size_t i = 0; i < path.size(); ++i) {
            EXPECT_EQ(back[i].translation, path[i].translation);
            EXPECT_NEAR(back[i].rotation.angularDistance(path[i].rotation), 0.0, 1e-12);
        }
    }
}

TEST(PathFile, WrongDimensionNamesTheLine) {
    ExtractionProblem p = peg();
    EXPECT_NE(errorOf("x,y,z\n0,0,0\n0,0\n", p).find("path.csv:3"), std::string::npos);
    EXPECT_NE(errorOf("x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1\n", p).find("path.csv:1"), std::string::npos);
    ExtractionProblem q = peg(true);
    EXPECT_NE(errorOf("x,y,z\n0,0,0\n", q).find("path.csv:1"), std::string::npos);
    EXPECT_NE(errorOf("0,0,0,0,0,0,2\n", q).find("quaternion"), std::string::npos);
}

TEST(PathFile, NaNAndGarbageNameTheLine) {
    ExtractionProblem p = peg();
    const std::string nan = errorOf("x,y,z\n0,0,0\n0,nan,1\n", p);
    EXPECT_NE(nan.find("path.csv:3"), std::string::npos) << nan;
    EXPECT_NE(nan.find("not finite"), std::string::npos) << nan;
    EXPECT_NE(errorOf("x,y,z\n0,0,0\n0,1mm,1\n", p).find("path.csv:3"), std::string::npos);
    EXPECT_NE(errorOf("x,y,z\n", p).find("no states"), std::string::npos);
}

TEST(PathFile, OutOfBoundsNamesTheLine) {
    ExtractionProblem p = peg();
    const std::string e = errorOf("x,y,z\n0,0,0\n0,0,1\n1e6,0,0\n", p);
    EXPECT_NE(e.find("path.csv:4"), std::string::npos) << e;
    EXPECT_NE(e.find("bounds"), std::string::npos) << e;
}

TEST(PathFile, MissingFile) { EXPECT_THROW(readPathCsv("/nonexistent/path.csv", peg()), InputError); }
