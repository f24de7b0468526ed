// End-to-end tests of `unbolt render` and `unbolt plan --render`: PNGs that exist, decode, and show the
// moving part's and a fixed part's colours; animations (GIF decoded back with giflib, MP4 through ffmpeg or a
// stand-in that records the raw frames) whose first frame is the start state, seen by a camera that does not move.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/tools/CliTestUtil.h"
#include "tools/render/Animation.h"
#include "tools/render/Image.h"
#include "tools/render/Renderer.h"
#include "tools/render/SceneImages.h"

namespace fs = std::filesystem;
using namespace unbolt::test;

namespace {

// Whether a pixel's dominant channel is the dominant channel of `colour` by a clear margin (the renderer
// shades and blends, so compare which channel leads rather than exact values).
bool looksLike(const std::uint8_t* p, const Eigen::Vector3f& colour) {
    int lead = 0;
    colour.maxCoeff(&lead);
    for (int c = 0; c < 3; ++c)
        if (c != lead && p[lead] < p[c] + 40) return false;
    return true;
}

std::size_t pixelsLike(const unbolt::render::Image& img, const Eigen::Vector3f& colour) {
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) n += looksLike(img.pixel(x, y), colour) ? 1 : 0;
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

// Mean absolute difference per channel (0..255) of two images of the same size.
double meanDifference(const unbolt::render::Image& a, const unbolt::render::Image& b) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    double sum = 0;
    for (int y = 0; y < std::min(a.height, b.height); ++y)
        for (int x = 0; x < std::min(a.width, b.width); ++x)
            for (int c = 0; c < 3; ++c) sum += std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c]));
    return sum / (3.0 * a.width * a.height);
}

// Of the pixels where `a` shows the fixed part's colour (part 1, by leading channel), the fraction that `b`
// shows with exactly the same value. A still camera keeps nearly all of them (only where the moving part
// passes do they change); a camera that moves or zooms between a and b shifts the fixed part's edges and
// shading, and keeps fewer.
double fixedPixelsKept(const unbolt::render::Image& a, const unbolt::render::Image& b) {
    std::size_t fixed = 0, kept = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const auto* p = a.pixel(x, y);
            if (!looksLike(p, unbolt::render::partColor(1))) continue;
            ++fixed;
            const auto* q = b.pixel(x, y);
            if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) ++kept;
        }
    EXPECT_GT(fixed, static_cast<std::size_t>(a.width) * a.height / 50) << "too few fixed-part pixels to judge";
    return fixed ? static_cast<double>(kept) / fixed : 0.0;
}

// One frame of raw RGB24 video (what ffmpeg reads on its stdin) as an Image.
unbolt::render::Image rawFrame(const std::string& raw, int width, int height, std::size_t frame) {
    unbolt::render::Image img;
    img.width = width;
    img.height = height;
    img.rgba.assign(static_cast<std::size_t>(width) * height * 4, 255);
    const std::size_t bytes = static_cast<std::size_t>(width) * height * 3;
    for (std::size_t i = 0; i < bytes / 3; ++i)
        for (int c = 0; c < 3; ++c) img.rgba[i * 4 + c] = static_cast<std::uint8_t>(raw[frame * bytes + i * 3 + c]);
    return img;
}

// Runs `unbolt render --scenario t-bolt --width 120 --height 90 ARGS` with a stand-in `ffmpeg` (a shell
// script of `body`) first on the PATH.
CliRun renderWithStandInFfmpeg(const fs::path& dir, const std::string& body, const std::string& args) {
    const fs::path bin = dir / "bin";
    fs::create_directories(bin);
    {
        std::ofstream sh(bin / "ffmpeg");
        sh << "#!/bin/sh\n" << body;
    }
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    return runShell("PATH=" + bin.string() + ":/usr/bin:/bin " + unboltBinary() +
                    " render --scenario t-bolt --width 120 --height 90 " + args);
}

}  // namespace

TEST(Render, StartAndEndShareOneFixedCamera) {
    // t-bolt slides sideways 56 mm: a framing of its own for start and end would move the block between them.
    const fs::path out = tempDir("render-fixed");
    const CliRun r = runUnbolt("render --scenario t-bolt --width 200 --height 150 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const auto start = unbolt::render::readPng(out / "start.png");
    const auto end = unbolt::render::readPng(out / "end.png");
    EXPECT_GT(fixedPixelsKept(start, end), 0.9);  // measured 97.5 %; framed each on its own (before): 76 %
    fs::remove_all(out);
}

TEST(Render, AnimateWritesAGifStartingAtTheStartWithAStillCamera) {
    const fs::path out = tempDir("render-gif");
    const fs::path gif = out / "t-bolt.gif";
    fs::create_directories(out);
    const CliRun r = runUnbolt("render --scenario t-bolt --width 200 --height 150 --animate " + gif.string() +
                               " --animate-frames 16 --fps 25 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(gif.string()), std::string::npos) << r.output;
    const auto anim = unbolt::render::readGif(gif);
    ASSERT_EQ(anim.frames.size(), 16u);
    ASSERT_EQ(anim.frames[0].width, 200);
    ASSERT_EQ(anim.frames[0].height, 150);
    // 25 fps = 4/100 s a frame; the first and last are held 0.5 s (13 frames).
    EXPECT_EQ(anim.delays[0], 52);
    EXPECT_EQ(anim.delays[1], 4);
    EXPECT_EQ(anim.delays[15], 52);
    // The first frame is start.png (same framing, same size) up to the 256-colour palette; the last is end.png.
    const auto start = unbolt::render::readPng(out / "start.png");
    const auto end = unbolt::render::readPng(out / "end.png");
    const double toStart = meanDifference(anim.frames[0], start), toEnd = meanDifference(anim.frames[0], end);
    EXPECT_LT(toStart, 2.0);
    EXPECT_GT(toEnd, 4 * toStart + 1.0) << "the first frame is not the start state";
    EXPECT_LT(meanDifference(anim.frames[15], end), 2.0);
    // The camera does not move: the fixed part keeps its exact pixels (palette indices) from frame to frame,
    // except where the bolt passes in front of or behind it (measured: 91-97 % kept; start.png against end.png
    // framed each on its own, as before the fixed camera: 76 %).
    for (std::size_t f = 1; f < anim.frames.size(); ++f)
        EXPECT_GT(fixedPixelsKept(anim.frames[0], anim.frames[f]), 0.85) << "frame " << f;
    fs::remove_all(out);
}

TEST(Render, AnimateMp4PipesRawFramesToFfmpeg) {
    // A stand-in ffmpeg on the PATH records its arguments and the raw RGB frames it is sent.
    const fs::path out = tempDir("render-mp4-pipe");
    const CliRun r = renderWithStandInFfmpeg(
        out,
        "for a; do last=$a; done\necho \"$@\" > " + (out / "args.txt").string() + "\ncat > " +
            (out / "frames.raw").string() + "\necho mp4 > \"$last\"\n",
        "--animate " + (out / "a.mp4").string() + " --animate-frames 12 --fps 10 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::exists(out / "a.mp4"));
    EXPECT_NE(readText(out / "args.txt").find("-pix_fmt rgb24 -s 120x90 -framerate 10"), std::string::npos)
        << readText(out / "args.txt");
    const std::string raw = readText(out / "frames.raw");
    const std::size_t frameBytes = 120 * 90 * 3;
    // 12 frames, the first and last held 0.5 s at 10 fps (5 periods each): 20 periods.
    ASSERT_EQ(raw.size(), 20 * frameBytes);
    const auto start = unbolt::render::readPng(out / "start.png");
    const auto end = unbolt::render::readPng(out / "end.png");
    EXPECT_EQ(meanDifference(rawFrame(raw, 120, 90, 0), start), 0.0) << "frame 0 is not start.png";
    EXPECT_EQ(meanDifference(rawFrame(raw, 120, 90, 19), end), 0.0) << "the last frame is not end.png";
    for (std::size_t f = 5; f < 15; ++f) EXPECT_GT(fixedPixelsKept(start, rawFrame(raw, 120, 90, f)), 0.85) << f;
    fs::remove_all(out);
}

TEST(Render, AnimateMp4WhenFfmpegFailsExitsTwoAndLeavesNoFile) {
    const fs::path out = tempDir("render-mp4-fail");
    const CliRun r = renderWithStandInFfmpeg(out, "echo 'stand-in ffmpeg: refusing' >&2\nexit 3\n",
                                             "--animate " + (out / "a.mp4").string() + " --animate-frames 12 --out " +
                                                 out.string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("ffmpeg"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("exit status 3"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out / "a.mp4"));
    EXPECT_FALSE(fs::exists(out / "a.mp4.tmp"));
    fs::remove_all(out);
}

TEST(Render, AnimateMp4WithTheRealFfmpeg) {
    if (!unbolt::render::findOnPath("ffmpeg") || !unbolt::render::findOnPath("ffprobe"))
        GTEST_SKIP() << "ffmpeg is not installed (tools/install-deps.sh installs it)";
    const fs::path out = tempDir("render-mp4");
    const CliRun r = runUnbolt("render --scenario u-bolt --width 121 --height 91 --animate " + (out / "u.mp4").string() +
                               " --animate-frames 12 --fps 10 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const CliRun probe = runShell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                  "stream=nb_read_frames,width,height -of csv=p=0 " + (out / "u.mp4").string());
    ASSERT_EQ(probe.code, 0) << probe.output;
    EXPECT_EQ(probe.output, "122,92,20\n");  // padded to even sizes; 12 frames + 2 x 4 held
    EXPECT_FALSE(fs::exists(out / "u.mp4.tmp"));
    fs::remove_all(out);
}

TEST(Render, AnimateMp4WithoutFfmpegExitsTwoSayingSo) {
    const fs::path empty = tempDir("render-no-ffmpeg");
    fs::create_directories(empty);
    for (const std::string& cmd : {"render --scenario socket --out " + (empty / "o").string(),
                                  "plan --scenario socket --time-limit 10 --out " + (empty / "p").string()}) {
        const CliRun r = runShell("PATH=" + empty.string() + " " + unboltBinary() + " " + cmd + " --animate " +
                                  (empty / "a.mp4").string());
        EXPECT_EQ(r.code, 2) << cmd << "\n" << r.output;
        EXPECT_NE(r.output.find("--animate"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("install"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("ffmpeg"), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("planning"), std::string::npos) << "refused before planning:\n" << r.output;
    }
    EXPECT_FALSE(fs::exists(empty / "p" / "result.json"));
    fs::remove_all(empty);
}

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

TEST(Render, FramesFollowTheRotation) {
    // A path that only turns the key 90 deg about its axis: the middle frame shows the key turned (not
    // moved), so it differs from the start frame, and the end frame differs from the middle one.
    const fs::path out = tempDir("render-turn");
    fs::create_directories(out);
    {
        std::ofstream csv(out / "turn.csv");
        csv << "x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1\n0,0,0,0,0,0.7071067811865476,0.7071067811865476\n";
    }
    const CliRun r = runUnbolt("render --scenario key-lock --width 160 --height 120 --frames 3 --path " +
                               (out / "turn.csv").string() + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const auto differ = [&](const char* f, const char* g) {
        const auto a = unbolt::render::readPng(out / f), b = unbolt::render::readPng(out / g);
        std::size_t n = 0;
        for (int y = 0; y < std::min(a.height, b.height); ++y)
            for (int x = 0; x < std::min(a.width, b.width); ++x)
                for (int c = 0; c < 3; ++c) n += std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])) > 30 ? 1 : 0;
        return n;
    };
    EXPECT_GT(differ("frame_000.png", "frame_001.png"), 50u);
    EXPECT_GT(differ("frame_001.png", "frame_002.png"), 50u);
    fs::remove_all(out);
}

TEST(Render, PoseAlongCountsATurnByHowFarThePartMoves) {
    unbolt::Pose turned, lifted;
    turned.rotation = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ());
    lifted = turned;
    lifted.translation.z() = 10.0 * 0.5 * M_PI;  // as far as the turn moves a point at radius 10
    const std::vector<unbolt::Pose> path = {unbolt::Pose{}, turned, lifted};
    const unbolt::Pose quarter = unbolt::render::poseAlong(path, 0.25, 10.0);
    EXPECT_NEAR(quarter.rotation.angularDistance(unbolt::Pose{}.rotation), 0.25 * M_PI, 1e-9);
    EXPECT_NEAR(quarter.translation.norm(), 0.0, 1e-12);
    const unbolt::Pose threeQuarters = unbolt::render::poseAlong(path, 0.75, 10.0);
    EXPECT_NEAR(threeQuarters.translation.z(), 0.5 * lifted.translation.z(), 1e-9);
    // In metres (radius 0.01, lift 0.01 x pi / 2) the same fractions give the same poses.
    lifted.translation.z() = 0.01 * 0.5 * M_PI;
    const unbolt::Pose metres = unbolt::render::poseAlong({unbolt::Pose{}, turned, lifted}, 0.25, 0.01);
    EXPECT_NEAR(metres.rotation.angularDistance(unbolt::Pose{}.rotation), 0.25 * M_PI, 1e-9);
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

TEST(Render, PlanWithAnimateAddsTheAnimationAfterPlanning) {
    const fs::path out = tempDir("plan-animate");
    const CliRun r = runUnbolt("plan --scenario socket --time-limit 10 --animate " + (out / "socket.gif").string() +
                               " --width 160 --height 120 --animate-frames 14 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::exists(out / "result.json"));
    const auto start = unbolt::render::readPng(out / "start.png");  // --animate implies --render
    EXPECT_EQ(start.width, 160);
    const auto anim = unbolt::render::readGif(out / "socket.gif");
    EXPECT_EQ(anim.frames.size(), 14u);
    EXPECT_LT(meanDifference(anim.frames[0], start), 2.0);
    EXPECT_LT(meanDifference(anim.frames.back(), unbolt::render::readPng(out / "end.png")), 2.0);
    fs::remove_all(out);
}

TEST(Render, HelpNamesTheAnimationOptions) {
    for (const char* cmd : {"render --help", "plan --help"}) {
        const CliRun r = runUnbolt(cmd);
        EXPECT_EQ(r.code, 0) << cmd;
        for (const char* option : {"--animate FILE", "--animate-frames N", "--fps F", "--width W", "ffmpeg"})
            EXPECT_NE(r.output.find(option), std::string::npos) << cmd << " lacks " << option << "\n" << r.output;
    }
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
        {"render --scenario socket --out /tmp/x --animate /tmp/x/a.avi", "--animate /tmp/x/a.avi"},
        {"render --scenario socket --out /tmp/x --animate /tmp/x/a.gif --animate-frames 1", "--animate-frames"},
        {"render --scenario socket --out /tmp/x --animate /tmp/x/a.gif --fps 0", "--fps"},
        {"render --scenario socket --out /tmp/x --animate /nonexistent-dir/a.gif", "/nonexistent-dir/a.gif"},
        {"plan --scenario socket --out /tmp/x --animate /tmp/x/a.webm", "--animate /tmp/x/a.webm"},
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
    // An animation of a path that does not move the part.
    {
        std::ofstream csv(dir / "still.csv");
        csv << "x,y,z\n0,0,0\n";
    }
    const CliRun still = runUnbolt("render --scenario socket --path " + (dir / "still.csv").string() + " --animate " +
                                   (dir / "a.gif").string() + " --out " + (dir / "o").string());
    EXPECT_EQ(still.code, 2) << still.output;
    EXPECT_NE(still.output.find("--animate"), std::string::npos) << still.output;
    EXPECT_NE(still.output.find("no path moves the part"), std::string::npos) << still.output;
    fs::remove_all(dir);
}

namespace {

// Pixels of the `rows` bottom rows that are caption ink (dark grey: every channel below 70; no part's colour
// or edge of t-bolt's is that dark).
std::size_t inkPixels(const unbolt::render::Image& img, int rows) {
    std::size_t n = 0;
    for (int y = img.height - rows; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const auto* p = img.pixel(x, y);
            n += p[0] < 70 && p[1] < 70 && p[2] < 70 ? 1 : 0;
        }
    return n;
}

std::size_t pathLinePixels(const unbolt::render::Image& img) {
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const auto* p = img.pixel(x, y);
            n += p[0] > 150 && p[2] > 150 && p[1] < 90 ? 1 : 0;
        }
    return n;
}

unbolt::Part part(const std::string& name, const unbolt::Mesh& mesh) {
    unbolt::Part p;
    p.name = name;
    p.mesh = mesh;
    return p;
}

// Pixel (column, row from the top) where `camera` sees the world point p in a width x height image.
std::pair<int, int> projected(const unbolt::render::Camera& camera, const Eigen::Vector3d& p, int width, int height) {
    const Eigen::Vector4d clip = camera.projection(double(width) / height) * camera.view() * p.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return {int((ndc.x() + 1) / 2 * width), int((1 - ndc.y()) / 2 * height)};
}

}  // namespace

TEST(Render, CaptionAndPathLineAreDrawnAndCanBeLeftOut) {
    const fs::path out = tempDir("render-caption");
    const std::string base = "render --scenario t-bolt --width 160 --height 120 --out ";
    ASSERT_EQ(runUnbolt(base + (out / "plain").string() + " --no-caption").code, 0);
    const CliRun r = runUnbolt(base + (out / "captioned").string() + " --path-line");
    ASSERT_EQ(r.code, 0) << r.output;
    for (const char* f : {"start.png", "end.png"}) {
        SCOPED_TRACE(f);
        const auto plain = unbolt::render::readPng(out / "plain" / f);
        const auto captioned = unbolt::render::readPng(out / "captioned" / f);
        EXPECT_LT(inkPixels(plain, 30), 5u);
        EXPECT_GT(inkPixels(captioned, 30), 40u);  // letters along the bottom
        EXPECT_EQ(pathLinePixels(plain), 0u);
        EXPECT_GT(pathLinePixels(captioned), 40u);  // the slide along the rail, 50 mm of 100
    }
    fs::remove_all(out);
}

TEST(Render, CutawayCutsTheMovingPartToo) {
    // The moving part is a hollow box (outer and inner shell) around a fixed cube: seen whole it hides the cube;
    // cut open, the cube shows in the middle.
    unbolt::Scene scene;
    unbolt::Mesh shell = unbolt::boxMesh({-2, -2, -2}, {2, 2, 2});
    shell.append(unbolt::boxMesh({-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}));
    scene.parts = {part("shell", shell), part("cube", unbolt::boxMesh({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}))};
    unbolt::render::Renderer renderer(64, 64, 1);
    const auto camera = unbolt::render::Camera::framing(scene.parts[0].bounds(), Eigen::Vector3d::UnitZ(), 1.0);
    unbolt::render::RenderStyle style;
    const auto whole = renderer.render(scene, unbolt::Pose{}, camera, style);
    style.cutaway = true;
    const auto cut = renderer.render(scene, unbolt::Pose{}, camera, style);
    const auto [cx, cy] = projected(camera, Eigen::Vector3d::Zero(), 64, 64);
    EXPECT_TRUE(looksLike(whole.pixel(cx, cy), unbolt::render::partColor(0)));
    EXPECT_TRUE(looksLike(cut.pixel(cx, cy), unbolt::render::partColor(1)));
}

TEST(Render, EdgesBehindATranslucentFaceShow) {
    // The far corner of a translucent fixed cube lies inside its front faces' outline: its edges show there.
    unbolt::Scene scene;
    scene.parts = {part("far", unbolt::boxMesh({20, 20, 20}, {21, 21, 21})),
                   part("cube", unbolt::boxMesh({-1, -1, -1}, {1, 1, 1}))};
    unbolt::render::Renderer renderer(96, 96, 1);
    const auto camera = unbolt::render::Camera::framing(scene.parts[1].bounds(), Eigen::Vector3d::UnitZ(), 1.0);
    Eigen::Vector3d farCorner;
    double farthest = -1;
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d c((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
        if ((c - camera.eye).norm() > farthest) farthest = (c - camera.eye).norm(), farCorner = c;
    }
    unbolt::render::RenderStyle style;
    style.edges = false;
    const auto without = renderer.render(scene, unbolt::Pose{}, camera, style);
    style.edges = true;
    const auto with = renderer.render(scene, unbolt::Pose{}, camera, style);
    const auto [x, y] = projected(camera, farCorner, 96, 96);
    int darkest = 255 * 3, plain = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const auto* p = with.pixel(x + dx, y + dy);
            darkest = std::min(darkest, p[0] + p[1] + p[2]);
        }
    const auto* q = without.pixel(x, y);
    plain = q[0] + q[1] + q[2];
    EXPECT_TRUE(looksLike(q, unbolt::render::partColor(1)));  // inside the cube's outline
    EXPECT_LT(darkest, plain - 60) << "no edge at the hidden corner";
}

TEST(Render, EndPoseMovesOnAlongTheExitUntilClear) {
    unbolt::Scene scene;
    scene.parts = {part("block", unbolt::boxMesh({4, 4, 4}, {6, 6, 6})),
                   part("housing", unbolt::boxMesh({0, 0, 0}, {10, 10, 10}))};
    const double margin = unbolt::render::kRunOutMargin * scene.scale();  // 1
    auto at = [](double x, double y, double z) {
        unbolt::Pose p;
        p.translation = Eigen::Vector3d(x, y, z);
        return p;
    };
    double runOut = -1;
    // Up 6: the block's top at 12, its bottom at 10, within the margin of the housing's top: on to 10 + 1.
    unbolt::Pose end = unbolt::render::runOutPose(scene, {at(0, 0, 0), at(0, 0, 6)}, &runOut);
    EXPECT_NEAR(end.translation.z(), 6 + margin, 1e-12);
    EXPECT_NEAR(runOut, margin, 1e-12);
    // The last segment sets the direction: sideways after the lift.
    end = unbolt::render::runOutPose(scene, {at(0, 0, 0), at(0, 0, 5), at(1, 0, 5)}, &runOut);
    EXPECT_NEAR(end.translation.x(), 10 + margin - 4, 1e-12);
    EXPECT_NEAR(end.translation.z(), 5, 1e-12);
    EXPECT_NEAR(runOut, 10 + margin - 5, 1e-12);
    // Clear already: the last pose itself.
    end = unbolt::render::runOutPose(scene, {at(0, 0, 0), at(0, 0, 9)}, &runOut);
    EXPECT_EQ(end.translation.z(), 9);
    EXPECT_EQ(runOut, 0.0);
}
