// What `plan` and `info` tell a user beyond the verdict: a warning for a path that holds only inside a large
// penetration tolerance, and the intake's report in the order it happens, with pieces named for what they are.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>
#include <sstream>

#include "core/MeshIO.h"
#include "tests/tools/CliTestUtil.h"

using namespace unbolt;
namespace fs = std::filesystem;

namespace {

/// A bar in a square tube of four walls (each its own OBJ object, so its own convex piece), `interference` wider
/// than the hole on every side: the assembled start penetrates by `interference` (0: it slides freely).
fs::path barInTube(const std::string& name, double interference) {
    const fs::path dir = test::tempDir(name);
    fs::create_directories(dir);
    const double w = 1.0 + interference;
    writeObj({boxMesh({-w, -w, -1}, {w, w, 10})}, dir / "0.obj");
    writeObj({boxMesh({-2, -2, 0}, {-1, 2, 10}), boxMesh({1, -2, 0}, {2, 2, 10}), boxMesh({-1, -2, 0}, {1, -1, 10}),
              boxMesh({-1, 1, 0}, {1, 2, 10})},
             dir / "1.obj");
    return dir;
}

}  // namespace

TEST(VerdictMessages, APathThatPenetratesAlongItsLengthIsWarnedAbout) {
    // --adaptive-tolerance: tolerance = start depth 0.1 + 1e-3 L, so the bar slides out 0.1 deep in every wall.
    const fs::path dir = barInTube("warn-tight", 0.1);
    const test::CliRun r = test::runUnbolt("plan --assembly " + dir.string() + " --adaptive-tolerance --time-limit 10 --out " +
                                     (dir / "out").string());
    ASSERT_EQ(r.code, 0) << r.output;  // solved: within the tolerance
    const auto result = nlohmann::json::parse(test::readText(dir / "out" / "result.json"));
    const auto& p = result["penetration"];
    EXPECT_NEAR(p["max_depth"].get<double>(), 0.1, 1e-3);
    EXPECT_GT(p["deep_share"].get<double>(), 0.8);  // in the tube for 10 of the path's ~10.3 units
    ASSERT_EQ(result["warnings"].size(), 1u) << result.dump(2);
    const std::string warning = result["warnings"][0];
    EXPECT_NE(warning.find("more than half the tolerance"), std::string::npos) << warning;
    EXPECT_NE(warning.find("adaptive: start depth 0.1"), std::string::npos) << warning;  // the rule that allowed it
    EXPECT_NE(r.output.find("warning      " + warning), std::string::npos) << r.output;  // in the summary too
    fs::remove_all(dir);
}

TEST(VerdictMessages, AFreePathGetsNoWarning) {
    const fs::path dir = barInTube("warn-free", -0.05);  // 0.05 of play on every side
    const test::CliRun r =
        test::runUnbolt("plan --assembly " + dir.string() + " --time-limit 10 --out " + (dir / "out").string());
    ASSERT_EQ(r.code, 0) << r.output;
    const auto result = nlohmann::json::parse(test::readText(dir / "out" / "result.json"));
    EXPECT_EQ(result["penetration"]["max_depth"].get<double>(), 0.0);
    EXPECT_EQ(result["penetration"]["deep_share"].get<double>(), 0.0);
    EXPECT_FALSE(result.contains("warnings")) << result.dump(2);
    EXPECT_EQ(r.output.find("warning "), std::string::npos) << r.output;
    fs::remove_all(dir);
}

TEST(VerdictMessages, InfoReportsTheRepairBeforeThePiecesAndCountsOpenComponentsOnce) {
    // A soup (what users bring): unwelded STL triangles, double-sided, open shells where the pieces met.
    const fs::path dir = test::tempDir("info-soup");
    const test::CliRun exported = test::runUnbolt("export --scenario t-bolt --soup --out " + dir.string());
    ASSERT_EQ(exported.code, 0) << exported.output;
    const test::CliRun r = test::runUnbolt("info --assembly " + dir.string());
    ASSERT_EQ(r.code, 0) << r.output;
    for (const std::string part : {"0.stl", "1.stl"}) {
        SCOPED_TRACE(part);
        const auto repair = r.output.find("repair       " + part + ": ");
        const auto pieces = r.output.find("pieces       " + part + ": ");
        ASSERT_NE(repair, std::string::npos) << r.output;
        ASSERT_NE(pieces, std::string::npos) << r.output;
        EXPECT_LT(repair, pieces) << r.output;  // the order it happens in (and the README's)
        // The stderr warning and the repair line give one count.
        const auto open = r.output.find(" open component", repair);
        const auto lineEnd = r.output.find('\n', repair);
        if (open == std::string::npos || open > lineEnd) continue;
        const auto numberStart = r.output.rfind(' ', open - 1) + 1;
        const std::string count = r.output.substr(numberStart, open - numberStart);
        EXPECT_NE(r.output.find("[warning] " + (dir / part).string() + ": " + count + " open component"),
                  std::string::npos)
            << r.output;
    }
    // Surface pieces are named as triangles, not as convex pieces: the part's line gives the pieces line's count.
    std::istringstream lines(r.output);
    std::map<std::string, std::string> partLine;
    std::size_t surfaceParts = 0;
    for (std::string line; std::getline(lines, line);) {
        const auto colon = line.find(": ");
        if (colon == std::string::npos) continue;
        const std::string name = line.substr(13, colon - 13);
        if (line.rfind("moving       ", 0) == 0 || line.rfind("fixed        ", 0) == 0) partLine[name] = line;
        if (line.rfind("pieces       ", 0) != 0) continue;
        const auto hacd = line.find(" from verified HACD, ");
        ASSERT_NE(hacd, std::string::npos) << line;
        const std::string surface = line.substr(hacd + 21, line.find(' ', hacd + 21) - hacd - 21);
        ASSERT_TRUE(partLine.count(name)) << name;
        if (surface == "0") {
            EXPECT_EQ(partLine[name].find("surface"), std::string::npos) << partLine[name];
        } else {
            ++surfaceParts;
            EXPECT_NE(partLine[name].find(", " + surface + " surface triangle"), std::string::npos) << partLine[name];
            EXPECT_EQ(partLine[name].find(surface + " convex pieces"), std::string::npos) << partLine[name];
        }
    }
    EXPECT_GE(surfaceParts, 2u) << r.output;  // the soup's open shells
    fs::remove_all(dir);
}
