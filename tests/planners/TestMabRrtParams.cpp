// The parameter table (planners/mabrrt/ParamTable.h): declared, range-checked and documented from one place.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/util/Exception.h>

#include "AnalyticProblems.h"
#include "MabRrtTestUtil.h"
#include "planners/MabRrt.h"
#include "planners/MabRrtParams.h"

namespace unbolt::planners {
namespace {

namespace ob = ompl::base;

TEST(MabRrtParams, DocsParametersMdIsTheGeneratedReference) {
    std::ifstream in(UNBOLT_SOURCE_DIR "/docs/parameters.md");
    ASSERT_TRUE(in) << "docs/parameters.md is missing: build the parameters_md target";
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), mabRrtParameterReference())
        << "docs/parameters.md is stale: `cmake --build build --target parameters_md` regenerates it";
}

TEST(MabRrtParams, EveryRowIsAnOmplParameterAndEveryOmplParameterARow) {
    auto p = test::makeBore();
    MabRrt planner(p.si);
    std::vector<std::string> declared;
    planner.params().getParamNames(declared);
    std::set<std::string> rows;
    for (const auto& row : mabRrtParamTable()) {
        EXPECT_TRUE(rows.insert(row.name).second) << row.name << " twice";
        EXPECT_TRUE(planner.params().hasParam(row.name)) << row.name;
        EXPECT_FALSE(row.doc.empty()) << row.name;
    }
    EXPECT_EQ(std::set<std::string>(declared.begin(), declared.end()), rows);
}

TEST(MabRrtParams, TheDefaultsAndThePaperValuesLieInTheirRanges) {
    EXPECT_NO_THROW(validateMabRrtParams(MabRrtParams()));
    EXPECT_NO_THROW(validateMabRrtParams(MabRrtParams::paper()));
}

TEST(MabRrtParams, AValueOutsideItsRangeIsAnErrorNamingTheParameterAndTheRange) {
    auto p = test::makeBore();
    const auto message = [&](const char* name, const char* value) -> std::string {
        MabRrt planner(p.si);
        planner.setProblemDefinition(p.pdef);
        if (!planner.params().setParam(name, value)) return "not set";
        try {
            planner.setup();
        } catch (const ompl::Exception& e) {
            return e.what();
        }
        return "accepted";
    };
    EXPECT_NE(message("cylinder_radius_quantile", "1.5").find("cylinder_radius_quantile = 1.5 is outside its range [0, 1]"),
              std::string::npos);
    EXPECT_NE(message("screw_walk_step", "0").find("screw_walk_step = 0 is outside its range > 0"), std::string::npos);
    EXPECT_NE(message("axis_probe_frame", "4").find("axis_probe_frame"), std::string::npos);
    EXPECT_NE(message("reanchor_backward_cos", "-2").find("[-1, 1]"), std::string::npos);
    EXPECT_NE(message("angular_rmin", "4").find("need angular_rmin <= angular_rmax"), std::string::npos);
    EXPECT_EQ(message("angular_rmin", "1"), "accepted");
}

TEST(MabRrtExtensions, ThePaperVariantIsTheCoreAloneAndMabRrtAnOrderedList) {
    auto p = test::makeBore();
    MabRrt paper(p.si, MabRrtParams::paper());
    paper.setProblemDefinition(p.pdef);
    paper.setup();
    EXPECT_TRUE(paper.extensionNames().empty());
    EXPECT_EQ(paper.armCount(), 3u);
    MabRrt best(p.si);
    best.setProblemDefinition(p.pdef);
    best.setup();
    const std::vector<std::string> order{"turn scan",   "axis probes",         "tilt scan",     "scan walks",
                                         "screw probe and walks", "arm: connect +axis", "arm: connect -axis",
                                         "arm: local +axis",      "arm: local -axis"};
    EXPECT_EQ(best.extensionNames(), order);  // R^3: no rotation arm
    EXPECT_EQ(best.armCount(), 7u);
    MabRrtParams pcaFrame;
    pcaFrame.probeFrame = MabRrtParams::kFramePca;  // the principal axes need Alg. 1 first: the probes go after it
    pcaFrame.connectArms = false;
    MabRrt after(p.si, pcaFrame);
    after.setProblemDefinition(p.pdef);
    after.setup();
    EXPECT_EQ(after.extensionNames(),
              (std::vector<std::string>{"axis probes", "screw probe and walks", "arm: local +axis", "arm: local -axis"}));
}

}  // namespace
}  // namespace unbolt::planners
