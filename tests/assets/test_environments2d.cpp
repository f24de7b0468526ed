#include <gtest/gtest.h>

#include <png.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include "assets/Environments2D.h"
#include "core/Errors.h"

using namespace unbolt;
using namespace unbolt::assets;
namespace ob = ompl::base;

namespace {

ob::ScopedState<> stateAt(const Problem2D& p, double x, double y) {
    ob::ScopedState<> s(p.si->getStateSpace());
    s[0] = x;
    s[1] = y;
    return s;
}

std::string tempPath(const std::string& name) { return std::string(UNBOLT_BINARY_DIR) + "/" + name; }

}  // namespace

TEST(Tunnels, StartValidAndGoalReachableAlongTheTunnel) {
    const auto tunnels = paperTunnels();
    ASSERT_EQ(tunnels.size(), 3u);
    const double widths[] = {5, 10, 15};
    for (std::size_t i = 0; i < 3; ++i) {
        const Environment2D& env = tunnels[i];
        EXPECT_EQ(env.title, "tunnel-" + std::to_string(static_cast<int>(widths[i])));
        Problem2D p = makeProblem2D(env);
        const auto start = stateAt(p, 0, 0);
        const auto goal = stateAt(p, env.goal.x(), env.goal.y());
        EXPECT_TRUE(p.si->isValid(start.get()));
        EXPECT_TRUE(p.si->checkMotion(start.get(), goal.get())) << env.title;
        EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(goal.get()));
        // The bars: just above and below the tunnel is blocked, and a straight motion across a bar is caught.
        const double h = 0.5 * widths[i];
        EXPECT_FALSE(env.isFree(Vec2(0, h + 1)));
        EXPECT_FALSE(env.isFree(Vec2(0, -h - 1)));
        EXPECT_TRUE(env.isFree(Vec2(0, h - 0.01)));
        EXPECT_FALSE(p.si->checkMotion(start.get(), stateAt(p, 0, h + 10).get()));
    }
}

TEST(Robustness2D, EnvironmentsHaveFreeReferencePaths) {
    const auto envs = robustnessEnvironments();
    ASSERT_EQ(envs.size(), 3u);
    for (const auto& env : envs) {
        ASSERT_GE(env.referencePath.size(), 2u);
        EXPECT_EQ(env.referencePath.front(), env.start);
        EXPECT_EQ(env.referencePath.back(), env.goal);
        for (std::size_t i = 0; i + 1 < env.referencePath.size(); ++i)
            EXPECT_TRUE(env.segmentFree(env.referencePath[i], env.referencePath[i + 1])) << env.title;
        // The start is enclosed: the straight line to the goal is blocked unless the path is one segment.
        if (env.referencePath.size() > 2) {
            EXPECT_FALSE(env.segmentFree(env.start, env.goal)) << env.title;
        }
        Problem2D p = makeProblem2D(env);
        EXPECT_TRUE(p.si->isValid(stateAt(p, 0, 0).get()));
    }
    EXPECT_THROW(makeRobustnessEnvironment("maze"), InputError);
}

TEST(Robustness2D, SlitIsNarrow) {
    const Environment2D env = makeRobustnessEnvironment("slit");
    EXPECT_TRUE(env.isFree(Vec2(11, 0.4)));
    EXPECT_FALSE(env.isFree(Vec2(11, 0.6)));
    EXPECT_FALSE(env.segmentFree(Vec2(0, 2), Vec2(30, 2)));
}

TEST(Robustness2D, RrtConnectSolvesTheLCorridor) {
    ompl::RNG::setSeed(7);
    Problem2D p = makeProblem2D(makeRobustnessEnvironment("l-corridor"));
    std::shared_ptr<ob::Planner> planner = std::make_shared<ompl::geometric::RRTConnect>(p.si);
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    EXPECT_TRUE(planner->solve(10.0));
}

TEST(OccupancyMap, LoadsAsciiAndBinaryPgm) {
    // 4 x 3 image, row 0 on top: a dark pixel at column 1 of the top row and column 3 of the bottom row.
    const std::string p2 = tempPath("assets_test_map_p2.pgm");
    {
        std::ofstream out(p2);
        out << "P2\n# a comment\n4 3\n255\n255 0 255 255\n200 255 255 255\n255 255 255 127\n";
    }
    OccupancyMap map = OccupancyMap::load(p2, 0.5, Vec2(-1, -1));
    EXPECT_EQ(map.width(), 4);
    EXPECT_EQ(map.height(), 3);
    EXPECT_TRUE(map.occupiedPixel(1, 0));
    EXPECT_TRUE(map.occupiedPixel(3, 2));
    EXPECT_FALSE(map.occupiedPixel(0, 1));  // 200 is light
    int dark = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) dark += map.occupiedPixel(c, r);
    EXPECT_EQ(dark, 2);
    // World coordinates: origin at the lower-left corner, 0.5 units per pixel, y up.
    EXPECT_FALSE(map.isFree(Vec2(-1 + 0.75, -1 + 1.25)));  // column 1, top row
    EXPECT_FALSE(map.isFree(Vec2(-1 + 1.75, -1 + 0.25)));  // column 3, bottom row
    EXPECT_TRUE(map.isFree(Vec2(-1 + 0.25, -1 + 0.25)));
    EXPECT_FALSE(map.isFree(Vec2(5, 5)));  // outside
    EXPECT_EQ(map.upper(), Vec2(1, 0.5));

    const std::string p5 = tempPath("assets_test_map_p5.pgm");
    {
        std::ofstream out(p5, std::ios::binary);
        out << "P5 4 3 255\n";
        const unsigned char px[12] = {255, 0, 255, 255, 200, 255, 255, 255, 255, 255, 255, 127};
        out.write(reinterpret_cast<const char*>(px), 12);
    }
    OccupancyMap bin = OccupancyMap::load(p5, 0.5, Vec2(-1, -1));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(bin.occupiedPixel(c, r), map.occupiedPixel(c, r));

    // An OMPL problem on it: start on a free pixel works, a start on the dark pixel throws.
    auto shared = std::make_shared<OccupancyMap>(map);
    EXPECT_NO_THROW(makeProblem2D(shared, Vec2(-0.75, -0.75), Vec2(0.75, 0.25)));
    try {
        makeProblem2D(shared, Vec2(-0.25, 0.25), Vec2(0.75, 0.25));
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("dark"), std::string::npos) << e.what();
    }
    std::remove(p2.c_str());
    std::remove(p5.c_str());
}

TEST(OccupancyMap, LoadsPng) {
    // 3 x 2 RGBA: a black opaque pixel, a red one (grey 54: dark) and light ones; a transparent pixel
    // composes onto white (free).
    const std::string path = tempPath("assets_test_map.png");
    const unsigned char px[] = {0,   0,   0,   255, 255, 0,   0,   255, 255, 255, 255, 255,
                                255, 255, 255, 255, 0,   0,   0,   0,   200, 200, 200, 255};
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = 3;
    image.height = 2;
    image.format = PNG_FORMAT_RGBA;
    ASSERT_TRUE(png_image_write_to_file(&image, path.c_str(), 0, px, 0, nullptr));
    OccupancyMap map = OccupancyMap::load(path, 2.0);
    EXPECT_EQ(map.width(), 3);
    EXPECT_EQ(map.height(), 2);
    EXPECT_TRUE(map.occupiedPixel(0, 0));
    EXPECT_TRUE(map.occupiedPixel(1, 0));
    EXPECT_FALSE(map.occupiedPixel(2, 0));
    EXPECT_FALSE(map.occupiedPixel(0, 1));
    EXPECT_FALSE(map.occupiedPixel(1, 1));
    EXPECT_FALSE(map.occupiedPixel(2, 1));
    EXPECT_FALSE(map.isFree(Vec2(1, 3)));  // top-left pixel, 2 units per pixel
    EXPECT_TRUE(map.isFree(Vec2(1, 1)));
    std::remove(path.c_str());
}

TEST(OccupancyMap, UnreadableFilesThrow) {
    EXPECT_THROW(OccupancyMap::load("/nonexistent/dir/map.pgm"), InputError);
    const std::string bad = tempPath("assets_test_not_an_image.pgm");
    {
        std::ofstream out(bad);
        out << "hello";
    }
    EXPECT_THROW(OccupancyMap::load(bad), InputError);
    {
        std::ofstream out(bad);
        out << "P2\n4 3\n255\n1 2 3\n";  // truncated
    }
    EXPECT_THROW(OccupancyMap::load(bad), InputError);
    {
        std::ofstream out(bad, std::ios::binary);
        out << "\x89PNG\r\n\x1a\n garbage";
    }
    EXPECT_THROW(OccupancyMap::load(bad), InputError);
    std::remove(bad.c_str());
}

std::string decodeError(const std::string& bytes) {
    try {
        OccupancyMap::decode(bytes, "map.bin");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(OccupancyMap, HugeDeclaredSizesAreRefusedBeforeAllocating) {
    // 10^6 x 10^6 pixels declared by a 20-byte header: refused by name, without a 1 TB allocation.
    const std::string huge = decodeError("P5 1000000 1000000 255\n\x01");
    EXPECT_NE(huge.find("larger than"), std::string::npos) << huge;
    EXPECT_NE(huge.find("map.bin"), std::string::npos) << huge;
    // Within the pixel budget but without the pixel data: truncated, also before allocating.
    const std::string p2 = decodeError("P2 10000 10000 255\n0 0 0\n");
    EXPECT_NE(p2.find("truncated"), std::string::npos) << p2;
    const std::string p5 = decodeError("P5 3 2 255\n\x01\x02");
    EXPECT_NE(p5.find("truncated"), std::string::npos) << p5;
    // The same bytes as a file and from memory decode to the same map.
    const auto map = OccupancyMap::decode(std::string("P5 3 2 255\n") + std::string("\x00\xff\x00\xff\xff\x00", 6),
                                          "mem");
    EXPECT_TRUE(map.occupiedPixel(0, 0));
    EXPECT_FALSE(map.occupiedPixel(1, 0));
    EXPECT_TRUE(map.occupiedPixel(2, 1));
}
