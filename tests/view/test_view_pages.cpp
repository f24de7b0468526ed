// tools/view: the encodings the pages read, display decimation, the planner file, the clearance profile and the
// page data. The pages themselves run in a browser: test_view.py and test_report.py.
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>

#include <cmath>
#include <cstring>

#include "assets/Scenarios.h"
#include "core/Errors.h"
#include "core/PathQuality.h"
#include "tools/view/MeshPack.h"
#include "tools/view/Page.h"
#include "tools/view/PlannerFile.h"
#include "tools/view/ReportPage.h"
#include "tools/view/ViewPage.h"

namespace unbolt::view {
namespace {

TEST(ViewPage, Base64MatchesRfc4648AndDeflateRoundTrips) {
    EXPECT_EQ(base64(""), "");
    EXPECT_EQ(base64("f"), "Zg==");
    EXPECT_EQ(base64("fo"), "Zm8=");
    EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
    std::string bytes;
    for (int i = 0; i < 100000; ++i) bytes.push_back(static_cast<char>((i * 7919) % 251));
    EXPECT_EQ(inflateBase64(deflateBase64(bytes)), bytes);
    EXPECT_THROW(inflateBase64("Zm9vYmFy"), InputError);  // base64, but not zlib data
}

TEST(ViewPage, ScriptSafeJsonHasNoClosingTagAndParsesTheSame) {
    const nlohmann::json j = {{"name", "a</script><script>alert(1)</script>"}};
    const std::string safe = scriptSafe(j.dump());
    EXPECT_EQ(safe.find("</"), std::string::npos);
    EXPECT_EQ(nlohmann::json::parse(safe), j);
    EXPECT_EQ(htmlEscape("<a href=\"x\">&</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;");
}

TEST(ViewPage, FillTemplateReplacesEverySlotAndRejectsMismatches) {
    EXPECT_EQ(fillTemplate("a @@X@@ b @@Y@@ @@X@@", {{"X", "1"}, {"Y", "@@Z@@"}}), "a 1 b @@Z@@ 1");
    EXPECT_THROW(fillTemplate("@@X@@ @@Y@@", {{"X", "1"}}), std::logic_error);  // Y has no value
    EXPECT_THROW(fillTemplate("@@X@@", {{"X", "1"}, {"Y", "2"}}), std::logic_error);  // no slot Y
    // The compiled-in templates have the slots their writers fill.
    for (const char* t : {"view.html", "report.html"}) EXPECT_NE(std::string(templateText(t)).find("@@DATA@@"), std::string::npos);
}

Mesh grid(int n) {  // a wavy n x n sheet, 2 n^2 triangles
    Mesh m;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) m.vertices.emplace_back(i, j, std::sin(0.1 * i) * std::cos(0.13 * j));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int a = i * (n + 1) + j;
            m.triangles.push_back({a, a + n + 1, a + 1});
            m.triangles.push_back({a + 1, a + n + 1, a + n + 2});
        }
    return m;
}

TEST(MeshPack, DecimationKeepsTheBudgetAndTheShape) {
    const Mesh fine = grid(250);  // 125000 triangles
    const Mesh shown = decimateForDisplay(fine, 20000);
    EXPECT_LE(shown.triangles.size(), 20000u);
    EXPECT_GT(shown.triangles.size(), 5000u);  // not collapsed to nothing
    const Aabb a = fine.bounds(), b = shown.bounds();
    EXPECT_TRUE(a.contains(b));
    EXPECT_LT((a.size() - b.size()).norm(), 0.05 * a.size().norm());
    const Mesh small = grid(10);
    EXPECT_EQ(decimateForDisplay(small, 20000).triangles, small.triangles);
}

TEST(MeshPack, PackedMeshHoldsFloatPositionsThenIndices) {
    const Mesh m = grid(3);
    const nlohmann::json j = packMesh(m);
    const std::string bytes = inflateBase64(j["data"].get<std::string>());
    ASSERT_EQ(bytes.size(), m.vertices.size() * 12 + m.triangles.size() * 12);
    float x;
    std::memcpy(&x, bytes.data() + 12 * 5, 4);  // vertex 5's x
    EXPECT_FLOAT_EQ(x, static_cast<float>(m.vertices[5].x()));
    std::uint32_t c;
    std::memcpy(&c, bytes.data() + m.vertices.size() * 12 + 12 * 2 + 8, 4);  // triangle 2's third index
    EXPECT_EQ(c, static_cast<std::uint32_t>(m.triangles[2][2]));
}

TEST(PlannerFile, TreeIsSampledToTheBudgetAndKeepsItsVertices) {
    const auto scenario = assets::makeScenario("cross-pin");
    const ExtractionProblem problem = makeProblem(scenario.scene);
    ompl::base::PlannerData data(problem.si);
    std::vector<ompl::base::ScopedState<>> states;  // PlannerData keys its vertices by state address
    states.reserve(40);
    std::vector<Pose> raw;
    for (int i = 0; i < 40; ++i) {
        Pose p;
        p.translation = {0.0, 0.0, -0.5 * i};
        states.emplace_back(problem.si);
        problem.setState(states.back().get(), p);
        data.addVertex(ompl::base::PlannerDataVertex(states.back().get()));
        if (i > 0) data.addEdge(static_cast<unsigned>(i - 1), static_cast<unsigned>(i));
        raw.push_back(p);
    }
    const nlohmann::json j = plannerJson(data, problem, raw, 10);
    const auto& tree = j["tree"];
    EXPECT_EQ(tree["edges_total"], 39);
    EXPECT_LE(tree["edges"].size(), 10u);
    EXPECT_TRUE(tree["sampled"].get<bool>());
    for (const auto& e : tree["edges"]) {
        ASSERT_LT(e[1].get<std::size_t>(), tree["vertices"].size());
        // An edge joins consecutive chain vertices: 0.5 apart in z.
        const double dz = tree["vertices"][e[0].get<std::size_t>()][2].get<double>() - tree["vertices"][e[1].get<std::size_t>()][2].get<double>();
        EXPECT_NEAR(dz, 0.5, 1e-5);
    }
    ASSERT_EQ(j["raw_path"].size(), 40u);
    EXPECT_DOUBLE_EQ(poseFromArray(j["raw_path"][7], "raw").translation.z(), -3.5);
    EXPECT_EQ(plannerJson(data, problem, raw, 100)["tree"]["sampled"], false);
}

TEST(ViewPage, ClearanceProfileFindsThePathsMinimum) {
    const auto scenario = assets::makeScenario("cross-pin");
    const ExtractionProblem problem = makeProblem(scenario.scene);
    const auto& path = scenario.referencePoses;
    const auto times = trackTimes(path, scenario.scene->movingRadius(), 1.0);
    ASSERT_EQ(times.size(), path.size());
    EXPECT_GT(times.back(), 0.0);
    const nlohmann::json c = clearanceProfile(problem, path, times, 200);
    ASSERT_GE(c["d"].size(), 200u);
    double lo = 1e300;
    for (const auto& d : c["d"]) lo = std::min(lo, d.get<double>());
    const ClearanceResult exact = minimumClearance(problem, path);
    EXPECT_GE(lo, exact.minimum - 1e-9);  // sampled more coarsely: never below the finer minimum
    EXPECT_NEAR(lo, exact.minimum, 0.1 * exact.minimum);  // the pin's clearance holds along the bore
    // Times rise along the path and end at the track's end.
    for (std::size_t i = 1; i < c["t"].size(); ++i) EXPECT_GE(c["t"][i].get<double>(), c["t"][i - 1].get<double>());
    EXPECT_NEAR(c["t"].back().get<double>(), times.back(), 1e-9);
}

TEST(ViewPage, ViewDataHoldsEveryPartAndTrack) {
    const auto scenario = assets::makeScenario("cross-pin");
    ViewInput in;
    in.scene = scenario.scene;
    Track t;
    t.poses = scenario.referencePoses;
    t.center = scenario.scene->rotationCenter();
    t.radius = scenario.scene->movingRadius();
    in.tracks.push_back(t);
    in.displayTriangles = 200;
    ViewStats stats;
    const nlohmann::json j = viewData(in, &stats);
    ASSERT_EQ(j["parts"].size(), scenario.scene->parts.size());
    EXPECT_EQ(j["tracks"][0]["poses"].size(), t.poses.size());
    EXPECT_FALSE(j["tracks"][0].contains("clearance"));  // no problem given
    for (const auto& p : j["parts"]) EXPECT_LE(p["mesh"]["triangles"].get<std::size_t>(), 200u);
    EXPECT_FALSE(stats.notes.empty());  // the decimated parts are named
}

}  // namespace
}  // namespace unbolt::view
