// End-to-end tests of `unbolt render` and `unbolt plan --render`: PNGs that exist, decode, and show the
// moving part's and a fixed part's colours.
#include <gtest/gtest.h>

#include "tests/tools/CliTestUtil.h"
#include "tools/render/Image.h"
#include "tools/render/Renderer.h"

namespace fs = std::filesystem;
using namespace unbolt::test;

namespace {

// Pixels whose dominant channel is the dominant channel of `colour` by a clear margin (the renderer
// shades and blends, so compare which channel leads rather than exact values).
std::size_t pixelsLike(const unbolt::render::Image& img, const Eigen::Vector3f& colour) {
    int lead = 0;
    colour.maxCoeff(&lead);
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const auto* p = img.pixel(x, y);
            bool leads = true;
            for (int c = 0; c < 3; ++c)
                if (c != lead && p[lead] < p[c] + 40) leads = false;
            if (leads) ++n;
        }
    return n;
}

void expectBothColours(const fs::path& png) {
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_GT(fs::file_size(png), 1000u) << png;
    const auto img = unbolt::render::readPng(png);
    const std::size_t total = static_cast<std::size_t>(img.width) * img.height;
    const std::size_t moving = pixelsLike(img, unbolt::render::partColor(0));
    const std::size_t fixed = pixelsLike(img, unbolt::render::partColor(1));
    EXPECT_GT(moving, total / 200) << png << ": moving part colour on " << moving << " of " << total << " pixels";
    EXPECT_GT(fixed, total / 200) << png << ": fixed part colour on " << fixed << " of " << total << " pixels";
}

}  // namespace

TEST(Render, ScenarioStartAndEndShowBothPartColours) {
    const fs::path out = tempDir("render");
    const CliRun r = runUnbolt("render --scenario eye-bolt --width 320 --height 240 --frames 3 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    expectBothColours(out / "start.png");
    expectBothColours(out / "end.png");
    for (const char* f : {"frame_000.png", "frame_001.png", "frame_002.png"}) EXPECT_TRUE(fs::exists(out / f)) << f;
    const auto img = unbolt::render::readPng(out / "start.png");
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 240);
    fs::remove_all(out);
}

TEST(Render, CutawayAndAGivenPath) {
    const fs::path out = tempDir("render-path");
    fs::create_directories(out);
    {
        std::ofstream csv(out / "path.csv");
        csv << "x,y,z\n0,0,0\n0,0,20\n0,0,60\n";
    }
    const CliRun r = runUnbolt("render --scenario ring-bolt --cutaway --width 320 --height 240 --path " +
                               (out / "path.csv").string() + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    expectBothColours(out / "start.png");
    expectBothColours(out / "end.png");
    fs::remove_all(out);
}

TEST(Render, PlanWithRenderWritesStartAndEnd) {
    const fs::path out = tempDir("plan-render");
    const CliRun r = runUnbolt("plan --scenario socket --time-limit 10 --render --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    expectBothColours(out / "start.png");
    expectBothColours(out / "end.png");
    fs::remove_all(out);
}

TEST(Render, BadArgumentsExitTwoNamingTheArgument) {
    struct Case {
        std::string args, mention;
    };
    const std::vector<Case> cases = {
        {"render --scenario socket", "--out"},
        {"render --out /tmp/x", "--scenario/--assembly"},
        {"render --scenario nope --out /tmp/x", "nope"},
        {"render --scenario socket --width 0 --out /tmp/x", "--width"},
        {"render --scenario socket --height abc --out /tmp/x", "--height"},
        {"render --scenario socket --frames -1 --out /tmp/x", "--frames"},
        {"render --scenario socket --path /nonexistent/path.csv --out /tmp/x", "/nonexistent/path.csv"},
        {"render --scenario socket --out /tmp/x --bogus", "--bogus"},
        {"render --scenario socket --out /tmp/x --cutaway=1", "--cutaway"},
        {"plan --scenario socket --out /tmp/x --render=yes", "--render"},
    };
    for (const auto& c : cases) {
        const CliRun r = runUnbolt(c.args);
        EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find(c.mention), std::string::npos) << c.args << "\n" << r.output;
    }
    // A path file with a malformed line names the file and line.
    const fs::path dir = tempDir("render-bad-path");
    fs::create_directories(dir);
    {
        std::ofstream csv(dir / "bad.csv");
        csv << "x,y,z\n0,0,0\n1,2\n";
    }
    const CliRun r = runUnbolt("render --scenario socket --path " + (dir / "bad.csv").string() + " --out " +
                               (dir / "o").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("bad.csv:3"), std::string::npos) << r.output;
    fs::remove_all(dir);
}
