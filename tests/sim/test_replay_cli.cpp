// `unbolt replay` and `unbolt plan --replay` end to end.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/tools/CliTestUtil.h"

using namespace unbolt::test;

namespace {
void write(const std::filesystem::path& f, const std::string& text) {
    std::filesystem::create_directories(f.parent_path());
    std::ofstream(f) << text;
}
}  // namespace

TEST(ReplayCli, PlanReplayRecordsTheVerdictAndReplayReadsThePath) {
    const auto dir = tempDir("replay");
    const CliRun plan = runUnbolt("plan --scenario t-bolt --planner bfs --time-limit 60 --replay --out " + dir.string());
    ASSERT_EQ(plan.code, 0) << plan.output;
    const auto result = nlohmann::json::parse(readText(dir / "result.json"));
    ASSERT_TRUE(result.contains("replay"));
    EXPECT_TRUE(result["replay"]["followed"].get<bool>());
    EXPECT_TRUE(result["replay"]["separated"].get<bool>());
    EXPECT_LE(result["replay"]["max_penetration"].get<double>(), result["penetration_tolerance"].get<double>());

    const CliRun replay = runUnbolt("replay --scenario t-bolt --path " + (dir / "path.csv").string() + " --out " +
                                    (dir / "r").string());
    EXPECT_EQ(replay.code, 0) << replay.output;
    EXPECT_NE(replay.output.find("PHYSICAL"), std::string::npos);
    const auto r = nlohmann::json::parse(readText(dir / "r" / "replay.json"));
    EXPECT_TRUE(r["physical"].get<bool>());
    std::filesystem::remove_all(dir);
}

TEST(ReplayCli, APathThroughTheLipsIsFlagged) {
    const auto dir = tempDir("replay-wall");
    write(dir / "wall.csv", "x,y,z\n0,0,0\n0,0,15\n");  // straight up through the slot's lips
    const CliRun r = runUnbolt("replay --scenario t-bolt --path " + (dir / "wall.csv").string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("did NOT follow"), std::string::npos) << r.output;
    std::filesystem::remove_all(dir);
}

TEST(ReplayCli, BadPathFilesExit2NamingTheLine) {
    const auto dir = tempDir("replay-bad");
    write(dir / "nan.csv", "x,y,z\n0,0,0\n0,nan,3\n");
    write(dir / "dim.csv", "x,y,z\n0,0,0\n0,0,3,1\n");
    write(dir / "far.csv", "x,y,z\n0,0,0\n0,0,1e5\n");
    const struct {
        const char* file;
        const char* needle;
    } cases[] = {{"nan.csv", "nan.csv:3"}, {"dim.csv", "dim.csv:3"}, {"far.csv", "far.csv:3"}};
    for (const auto& c : cases) {
        const CliRun r = runUnbolt("replay --scenario t-bolt --path " + (dir / c.file).string());
        EXPECT_EQ(r.code, 2) << c.file << ": " << r.output;
        EXPECT_NE(r.output.find(c.needle), std::string::npos) << r.output;
    }
    const CliRun se3 = runUnbolt("replay --scenario t-bolt --rotation --path " + (dir / "nan.csv").string());
    EXPECT_EQ(se3.code, 2);
    EXPECT_NE(se3.output.find("nan.csv:1"), std::string::npos) << se3.output;
    // Without --path an assembly folder has nothing to replay; a built-in replays its reference path.
    const CliRun none = runUnbolt("replay --assembly " + dir.string());
    EXPECT_EQ(none.code, 2);
    EXPECT_NE(none.output.find("--path"), std::string::npos) << none.output;
    std::filesystem::remove_all(dir);
}

TEST(ReplayCli, ABuiltInWithoutAPathReplaysItsReferencePathWithItsTurn) {
    const CliRun straight = runUnbolt("replay --scenario t-bolt");
    EXPECT_EQ(straight.code, 0) << straight.output;
    EXPECT_NE(straight.output.find("PHYSICAL"), std::string::npos) << straight.output;
    const CliRun turned = runUnbolt("replay --scenario key-lock");
    EXPECT_EQ(turned.code, 0) << turned.output;
    EXPECT_NE(turned.output.find("the path turns 90 deg"), std::string::npos) << turned.output;
}
