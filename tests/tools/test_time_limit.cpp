// `plan --time-limit T` ends within T + max(1 s, 5 %) on parts of a thousand pieces each: the termination
// condition is polled inside every motion check, not only between planner iterations.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/MeshIO.h"
#include "tests/tools/CliTestUtil.h"

using namespace unbolt;
namespace fs = std::filesystem;

TEST(TimeLimit, PlanOnTwoThousandPieceAssemblyReturnsWithinTheLimit) {
    const fs::path dir = test::tempDir("time-limit");
    fs::create_directories(dir);
    // Moving: a 10 x 10 x 10 block of touching cubes (1,000 pieces); fixed: a closed shell of 1,014 tiles,
    // 1 mm of play: it can never come out, so the planner runs until the limit.
    std::vector<Mesh> cubes, tiles;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
            for (int k = 0; k < 10; ++k) cubes.push_back(boxMesh({1.0 * i, 1.0 * j, 1.0 * k}, {i + 1.0, j + 1.0, k + 1.0}));
    const double lo = -1.0, hi = 11.0, step = (hi - lo) / 13.0;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side)
            for (int a = 0; a < 13; ++a)
                for (int b = 0; b < 13; ++b) {
                    Eigen::Vector3d l, h;
                    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                    l[axis] = side ? hi : lo - 1.0;
                    h[axis] = side ? hi + 1.0 : lo;
                    l[u] = lo - 1.0 + (hi - lo + 2.0) * a / 13.0;
                    h[u] = lo - 1.0 + (hi - lo + 2.0) * (a + 1) / 13.0;
                    l[v] = lo - 1.0 + (hi - lo + 2.0) * b / 13.0;
                    h[v] = lo - 1.0 + (hi - lo + 2.0) * (b + 1) / 13.0;
                    tiles.push_back(boxMesh(l, h));
                }
    (void)step;
    writeObj(cubes, dir / "0.obj");
    writeObj(tiles, dir / "1.obj");
    const auto out = dir / "out";
    const auto run = test::runUnbolt("plan --assembly " + dir.string() + " --time-limit 5 --seed 1 --out " + out.string());
    EXPECT_EQ(run.code, 1) << run.output;  // not solved
    const auto result = nlohmann::json::parse(test::readText(out / "result.json"));
    EXPECT_FALSE(result["solved"].get<bool>());
    EXPECT_LE(result["time_s"].get<double>(), 6.0) << run.output;
    EXPECT_GE(result["time_s"].get<double>(), 4.9);
    EXPECT_NE(run.output.find("1000 convex pieces"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("1014 convex pieces"), std::string::npos) << run.output;
}
