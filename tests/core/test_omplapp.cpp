// OMPL.app problem files: the .cfg reader, OMPL.app's robot frame, goal poses, the .path format.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/Errors.h"
#include "core/MeshIO.h"
#include "core/OmplAppMesh.h"
#include "core/OmplAppProblem.h"
#include "core/PathCheck.h"
#include "core/PoseGoal.h"
#include "core/ReversedPlanner.h"
#include "tests/core/TestGeometry.h"

namespace fs = std::filesystem;
using namespace unbolt;
using namespace unbolt::test;

namespace {

// Every random draw of this suite (the planners' samples) from one seed, set before any generator exists.
const bool kSeeded = (ompl::RNG::setSeed(5), true);

/// A tetrahedron with vertices far from symmetric: its OMPL.app centre (mean vertex) differs from its box centre.
Mesh tetra(const Eigen::Vector3d& o) {
    Mesh m;
    m.vertices = {o, o + Eigen::Vector3d(4, 0, 0), o + Eigen::Vector3d(0, 1, 0), o + Eigen::Vector3d(0, 0, 2)};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    return m;
}

const std::string kVolume =
    "volume.min.x = -40\nvolume.min.y = -40\nvolume.min.z = -40\nvolume.max.x = 40\nvolume.max.y = 40\n"
    "volume.max.z = 40\n";

std::string cfgText(const std::string& extra, const std::string& goal = "goal.x = 0\ngoal.y = 0\ngoal.z = 30\n") {
    return "[problem]\nname = tetra-box\nrobot = robot.dae\nworld = world.dae\n"
           "start.x = 1\nstart.y = 0.25\nstart.z = 0.5\nstart.axis.x = 0\nstart.axis.y = 0\nstart.axis.z = 1\n"
           "start.theta = 0.3\n" +
           goal + "goal.axis.x = 1\ngoal.axis.y = 1\ngoal.axis.z = 0\ngoal.theta = 0.7\n" + extra;
}

/// A folder with a tetrahedron robot and a box world below it, and problem.cfg from `text`.
fs::path writeProblem(const std::string& name, const std::string& text) {
    const fs::path dir = freshDir(name);
    writeText(dir / "robot.dae", colladaText({tetra({-1, -2, 3})}));
    writeText(dir / "world.dae", colladaText({boxMesh({-20, -20, -10}, {20, 20, -5})}));
    writeText(dir / "problem.cfg", text);
    return dir;
}

ProblemOptions se3() {
    ProblemOptions o;
    o.rotation = true;
    return o;
}

std::string loadError(const fs::path& cfg) {
    try {
        loadOmplAppProblem(cfg);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(OmplAppConfig, ReadsEveryKeyAndReportsWhatItDoesNotUse) {
    const OmplAppConfig cfg = parseOmplAppConfig(
        cfgText("threshold = 0.01\nvolume.min.x = -50\nvolume.min.y = -50\nvolume.min.z = -50\nvolume.max.x = 50\n"
                "volume.max.y = 50\nvolume.max.z = 50\nobjective = length\n[benchmark]\ntime_limit = 2.5\n"
                "run_count = 7\nmem_limit = 100\n[planner]\nkpiece.range = 2\nrrtconnect =\nrrtconnect.range = 3\n"
                "sbl =\nrrtconnect =\nrrtconnect.range = 4\nproblem.longest_valid_segment_fraction = 0.2\n"),
        "p.cfg");
    EXPECT_EQ(cfg.name, "tetra-box");
    EXPECT_EQ(cfg.robot, "robot.dae");
    EXPECT_DOUBLE_EQ(cfg.start.position.y(), 0.25);
    EXPECT_DOUBLE_EQ(cfg.goal.theta, 0.7);
    EXPECT_DOUBLE_EQ(*cfg.threshold, 0.01);
    EXPECT_DOUBLE_EQ(cfg.volumeMax->z(), 50);
    EXPECT_DOUBLE_EQ(*cfg.timeLimit, 2.5);
    EXPECT_EQ(*cfg.runCount, 7);
    // OMPL.app's instances: an option makes one where its planner has none (kpiece), else goes to the last one.
    std::vector<std::string> names;
    for (const auto& p : cfg.planners) names.push_back(p.name);
    EXPECT_EQ(names, (std::vector<std::string>{"kpiece", "rrtconnect", "sbl", "rrtconnect"}));
    ASSERT_EQ(cfg.planners[0].options.size(), 1u);
    EXPECT_EQ(cfg.planners[0].options[0].name, "range");
    EXPECT_EQ(cfg.planners[0].options[0].value, "2");
    ASSERT_EQ(cfg.planners[1].options.size(), 1u);
    EXPECT_EQ(cfg.planners[1].options[0].value, "3");
    EXPECT_TRUE(cfg.planners[2].options.empty());
    ASSERT_EQ(cfg.planners[3].options.size(), 1u);
    EXPECT_EQ(cfg.planners[3].options[0].value, "4");
    EXPECT_EQ(cfg.ignored.size(), 3u);  // objective, mem_limit, problem.longest_valid_segment_fraction
    EXPECT_THROW(parseOmplAppConfig(cfgText("[planner]\nrrt.range =\n"), "p.cfg"), InputError);
    EXPECT_THROW(parseOmplAppConfig(cfgText("[planner]\n.range = 1\n"), "p.cfg"), InputError);
    EXPECT_EQ(mapOmplAppPlanner("rrtconnect", {"mabrrt", "rrtconnect"}), "rrtconnect");
    EXPECT_EQ(mapOmplAppPlanner("sbl", {"mabrrt", "rrtconnect"}), "");
    // setAxisAngle normalises the axis: 0.7 rad about (1, 1, 0)/sqrt(2).
    const Eigen::Quaterniond q = cfg.goal.rotation();
    EXPECT_NEAR(q.w(), std::cos(0.35), 1e-15);
    EXPECT_NEAR(q.x(), std::sin(0.35) / std::sqrt(2.0), 1e-15);
}

// OMPL.app puts a robot vertex x at Q (x - c_o) + T, c_o the mean vertex as assimp reads the file. A .cfg problem
// loaded by unbolt must put every robot vertex where OMPL.app does, at the start and at the goal.
TEST(OmplAppProblem, PosesPlaceTheRobotWhereOmplAppDoes) {
    const fs::path dir = writeProblem("omplapp-frame", cfgText(kVolume + "[unbolt]\npenetration_tolerance = 0.001\n"));
    auto scene = loadOmplAppProblem(dir / "problem.cfg");
    const OmplAppFrame& frame = scene->omplApp->frame;
    // The mean of the tetrahedron's 4 vertices (each is in 3 faces of distinct normals, so it appears 3 times).
    const Mesh robot = tetra({-1, -2, 3});
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& v : robot.vertices) mean += v / 4.0;
    EXPECT_LT((frame.robotCenter - mean).norm(), 1e-6);
    EXPECT_GT((frame.robotCenter - robot.bounds().center()).norm(), 0.1);  // not the box centre

    const OmplAppConfig& cfg = scene->omplApp->config;
    const Eigen::Vector3d c = scene->rotationCenter();
    ASSERT_TRUE(scene->goal);
    for (const auto& [state, pose] : {std::pair{cfg.start, Pose{}}, std::pair{cfg.goal, scene->goal->pose}}) {
        const Eigen::Quaterniond q = state.rotation();
        // The moving part's mesh is the robot placed at the start; a pose moves it from there.
        const Aabb placed = [&] {
            Aabb b;
            for (const auto& v : scene->moving().mesh.vertices) b.add(applyPose(pose, c, v));
            return b;
        }();
        Aabb expected;
        for (const auto& v : robot.vertices) expected.add(q * (v - frame.robotCenter) + state.position);
        EXPECT_LT((placed.min - expected.min).norm(), 1e-5);
        EXPECT_LT((placed.max - expected.max).norm(), 1e-5);
    }
    // And the conversion is a bijection.
    ompl::RNG rng(3);
    for (int i = 0; i < 50; ++i) {
        Pose p;
        p.translation = {rng.uniformReal(-9, 9), rng.uniformReal(-9, 9), rng.uniformReal(-9, 9)};
        double q[4];
        rng.quaternion(q);
        p.rotation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
        const Pose back = poseFromOmplApp(omplAppFromPose(p, frame, c), frame, c);
        EXPECT_LT((back.translation - p.translation).norm(), 1e-12);
        EXPECT_LT(back.rotation.angularDistance(p.rotation), 1e-12);
    }
}

TEST(OmplAppProblem, GoalPoseToleranceAndVolumeMakeTheProblem) {
    const fs::path dir = writeProblem(
        "omplapp-problem",
        cfgText("threshold = 0.5\nvolume.min.x = -40\nvolume.min.y = -40\nvolume.min.z = -4\nvolume.max.x = 40\n"
                "volume.max.y = 40\nvolume.max.z = 40\n[unbolt]\npenetration_tolerance = 0.001\n"));
    auto scene = loadOmplAppProblem(dir / "problem.cfg");
    const ExtractionProblem p = makeProblem(scene, se3());
    ASSERT_TRUE(p.goalPose);
    EXPECT_DOUBLE_EQ(p.goalPose->tolerance, 0.5);
    EXPECT_EQ(p.startStatus, StartStatus::Valid);
    const auto* goal = dynamic_cast<const PoseGoal*>(p.pdef->getGoal().get());
    ASSERT_NE(goal, nullptr);
    EXPECT_DOUBLE_EQ(goal->getThreshold(), 0.5);
    // Bounds: the volume, less the start position (where the reference point is at the assembled pose).
    const auto& b = p.si->getStateSpace()->as<ompl::base::SE3StateSpace>()->getBounds();
    EXPECT_DOUBLE_EQ(b.low[2], -4 - 0.5);
    EXPECT_DOUBLE_EQ(b.high[0], 40 - 1);
    // --goal-tolerance overrides the file's threshold.
    ProblemOptions o = se3();
    o.goalTolerance = 0.0;
    EXPECT_DOUBLE_EQ(makeProblem(scene, o).goalPose->tolerance, 0.0);
}

TEST(OmplAppProblem, PlannersReachTheGoalPoseBothWays) {
    const fs::path dir = writeProblem("omplapp-plan", cfgText(kVolume + "[unbolt]\npenetration_tolerance = 0.001\n"));
    auto scene = loadOmplAppProblem(dir / "problem.cfg");
    const ExtractionProblem p = makeProblem(scene, se3());
    for (bool reversed : {false, true}) {
        p.pdef->clearSolutionPaths();
        ompl::base::PlannerPtr planner = std::make_shared<ompl::geometric::RRTConnect>(p.si);
        if (reversed) planner = std::make_shared<ReversedPlanner>(planner);
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << reversed;
        const auto states = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates();
        const std::vector<Pose> path = posesOf(p, states);
        EXPECT_LT(path.front().translation.norm(), 1e-12) << reversed;  // starts at the start
        const PathCheckResult check = checkPath(p, path);
        EXPECT_TRUE(check.valid) << reversed;
        EXPECT_TRUE(check.endsInGoal) << reversed;  // exactly on the goal pose (OMPL's threshold)
        EXPECT_LT((path.back().translation - scene->goal->pose.translation).norm(), 1e-9) << reversed;
    }
}

TEST(OmplAppPath, WritesOmplAppStatesAndReadsThemBack) {
    const fs::path dir = writeProblem("omplapp-path", cfgText(kVolume + "[unbolt]\npenetration_tolerance = 0.001\n"));
    auto scene = loadOmplAppProblem(dir / "problem.cfg");
    const std::vector<Pose> path = {Pose{}, scene->goal->pose};
    const std::string text = formatOmplAppPath(path, *scene);
    // The first line is the .cfg's start state, the last its goal state: x y z qx qy qz qw.
    std::istringstream in(text);
    double v[7];
    for (double& x : v) in >> x;
    const OmplAppConfig& cfg = scene->omplApp->config;
    EXPECT_NEAR(v[0], cfg.start.position.x(), 1e-12);
    EXPECT_NEAR(v[6], cfg.start.rotation().w(), 1e-12);
    for (double& x : v) in >> x;
    EXPECT_NEAR(v[2], cfg.goal.position.z(), 1e-9);
    EXPECT_NEAR(std::abs(v[3]), std::abs(cfg.goal.rotation().x()), 1e-9);
    const std::vector<Pose> back = parseOmplAppPath(text, "p.path", *scene, true);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_LT((back[1].translation - path[1].translation).norm(), 1e-9);
    EXPECT_LT(back[1].rotation.angularDistance(path[1].rotation), 1e-9);
    // A turned state does not fit a translation-only problem; a short line is named with its line number.
    EXPECT_THROW(parseOmplAppPath(text, "p.path", *scene, false), InputError);
    try {
        parseOmplAppPath("1 2 3 0 0 0 1\n1 2 3\n", "p.path", *scene, true);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("p.path:2"), std::string::npos) << e.what();
    }
}

TEST(OmplAppProblem, StartOrGoalInCollisionNamesTheKeys) {
    // The world box is at z in [-10, -5]; a start at z = -6 puts the tetrahedron into it.
    std::string text = cfgText("[unbolt]\npenetration_tolerance = 0.001\n");
    text.replace(text.find("start.z = 0.5"), 13, "start.z = -6");
    const std::string start = loadError(writeProblem("omplapp-start", text) / "problem.cfg");
    EXPECT_NE(start.find("problem.cfg"), std::string::npos) << start;
    EXPECT_NE(start.find("start.x/y/z"), std::string::npos) << start;
    const std::string goal = loadError(
        writeProblem("omplapp-goal", cfgText("[unbolt]\npenetration_tolerance = 0.001\n",
                                             "goal.x = 0\ngoal.y = 0\ngoal.z = -7\n")) /
        "problem.cfg");
    EXPECT_NE(goal.find("goal.x/y/z"), std::string::npos) << goal;
    EXPECT_NE(goal.find("penetrates"), std::string::npos) << goal;
}

TEST(AssemblyGoalPose, ScenarioJsonGoalIsAGoalPose) {
    const fs::path dir = freshDir("assembly-goal");
    writeObj({boxMesh({-1, -1, 0}, {1, 1, 2})}, dir / "0.obj");
    writeObj({boxMesh({-5, -5, -3}, {5, 5, -1})}, dir / "1.obj");
    writeText(dir / "scenario.json",
              R"({"rotation": true, "goal": {"position": [0, 0, 4], "orientation": [0, 0, 0.7071067811865476, 0.7071067811865476], "tolerance": 0.01}})");
    auto scene = loadAssembly(dir);
    ASSERT_TRUE(scene->goal);
    EXPECT_DOUBLE_EQ(scene->goal->pose.translation.z(), 4);
    EXPECT_DOUBLE_EQ(scene->goal->tolerance, 0.01);
    const ExtractionProblem p = makeProblem(scene, se3());
    ASSERT_TRUE(p.goalPose);
    ompl::base::ScopedState<> s(p.si);
    p.setState(s.get(), scene->goal->pose);
    EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(s.get()));
    p.setState(s.get(), at(0, 0, 4.1));
    EXPECT_FALSE(p.pdef->getGoal()->isSatisfied(s.get()));
    // Export keeps the goal; a goal inside the plate is an error naming scenario.json's "goal".
    const fs::path out = freshDir("assembly-goal-out");
    exportAssembly(*scene, out);
    EXPECT_DOUBLE_EQ(loadAssembly(out)->goal->pose.translation.z(), 4);
    writeText(dir / "scenario.json", R"({"goal": {"position": [0, 0, -2]}})");
    try {
        loadAssembly(dir);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("scenario.json \"goal\""), std::string::npos) << e.what();
    }
    writeText(dir / "scenario.json", R"({"goal": {"position": [0, 0]}})");
    EXPECT_THROW(loadAssembly(dir), InputError);
}

// The loader's coordinates are the file's decimals, not assimp's single-precision reading of them; two objects whose
// values differ below single precision keep their own (each from its own group), in Collada and in OBJ.
TEST(OmplAppMesh, RestoresTheWrittenCoordinatesObjectByObject) {
    const fs::path dir = fs::temp_directory_path() / "unbolt-omplapp-mesh";
    fs::create_directories(dir);
    Mesh a = tetra({0.1, 0.2, 0.3});
    Mesh b = tetra({0.1, 0.2, 0.3});
    b.vertices[1].x() += 1e-12;  // the same float as a's, another double
    ASSERT_EQ(static_cast<float>(a.vertices[1].x()), static_cast<float>(b.vertices[1].x()));
    const fs::path dae = dir / "two.dae", obj = dir / "two.obj";
    {
        std::ofstream(dae) << colladaText({a, b});
    }
    writeObj({a, b}, obj);
    for (const fs::path& file : {dae, obj}) {
        SCOPED_TRACE(file.string());
        Part part;
        for (const Mesh& m : loadMeshObjects(file)) {
            part.objects.push_back(m);
            part.mesh.append(m);
        }
        ASSERT_EQ(part.objects.size(), 2u);
        EXPECT_NE(part.objects[0].vertices[0].x(), 0.1);  // assimp's reading: a float
        EXPECT_EQ(restoreWrittenCoordinates(part, file), 8u);
        for (std::size_t k = 0; k < 2; ++k) {
            const Mesh& written = k == 0 ? a : b;
            for (const auto& v : part.objects[k].vertices) {
                const bool found = std::find(written.vertices.begin(), written.vertices.end(), v) != written.vertices.end();
                EXPECT_TRUE(found) << k << ": " << v.transpose();
            }
        }
        ASSERT_EQ(part.mesh.vertices.size(), 8u);
        EXPECT_EQ(part.mesh.vertices[4], part.objects[1].vertices[0]);
    }
    // A vertex no written value reads as (moved after reading) stays as it is; other formats are left alone.
    const fs::path one = dir / "one.dae";
    {
        std::ofstream(one) << colladaText({a});
    }
    Part moved;
    moved.objects = loadMeshObjects(one);
    moved.objects[0].vertices[0].x() += 0.5;
    EXPECT_EQ(restoreWrittenCoordinates(moved, one), 3u);
    EXPECT_EQ(moved.mesh.vertices.size(), 4u);
    EXPECT_EQ(restoreWrittenCoordinates(moved, dir / "two.stl"), 0u);
}
