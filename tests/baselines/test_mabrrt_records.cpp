// The recorded behaviour of `mabrrt` and `mabrrt-paper`: on every built-in scenario, seeds 1-3, in mm and
// in m, each run's tree fingerprint, path and collision-check count, compared exactly with
// tests/baselines/data/mabrrt_records.json. A restructuring of planners/ that changes any tree or path
// fails here. A third set, mabrrt without axis probes and with re-anchoring (seed 1), reaches the RRT loop's
// extension arms, which mabrrt's probes rarely leave work for.
//
// Each run is built as the registry builds it (face-normal directions, contact length and turn radius for
// mabrrt) and stops after a fixed number of collision checks (as `unbolt plan --max-checks`), never on the
// clock: the records are the same on any machine and under any load. Each run is a forked child that seeds
// OMPL first and then builds its scene and problem, as `unbolt plan --seed` does in a fresh process, so a
// run's record does not depend on the runs before it.
//
// UNBOLT_WRITE_RECORDS=FILE writes the records to FILE instead of comparing them (to record them once).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "assets/Primitives.h"
#include "assets/Scenarios.h"
#include "registry/PlannerRegistry.h"
#include "core/Problem.h"
#include "planners/MabRrt.h"
#include "planners/TreeFingerprint.h"

namespace unbolt {
namespace {

using nlohmann::json;

/// Collision checks per run: enough for the turn scan, the axis probes with their slides, the screw walks
/// and the RRT loop to run somewhere in the set (checked by CoverEveryExtension), small enough for the
/// whole set to take seconds.
constexpr std::uint64_t kBudget = 4000;
/// mabrrt+arms on the scenarios that need rotation: its three scale searches (translation, angular, joint)
/// take most of kBudget before the loop starts.
constexpr std::uint64_t kRotationArmsBudget = 16000;
constexpr const char* kRecords = UNBOLT_TEST_DATA_DIR "/mabrrt_records.json";

struct RunKey {
    std::string planner, scenario, units;
    unsigned int seed;
    std::uint64_t budget{kBudget};
    std::string name() const { return planner + "/" + scenario + "/" + units + "/" + std::to_string(seed); }
};

/// "mabrrt+arms": mabrrt without its axis probes and with re-anchoring, so that the RRT loop's extension arms
/// (connect, rotation) and re-anchoring run too (mabrrt's probes solve most built-ins before the loop starts).
constexpr const char* kArmsVariant = "mabrrt+arms";

std::vector<RunKey> allRuns() {
    std::vector<RunKey> runs;
    for (const char* planner : {"mabrrt", "mabrrt-paper"})
        for (const auto& info : assets::builtinScenarios())
            for (const char* units : {"mm", "m"})
                for (unsigned int seed = 1; seed <= 3; ++seed) runs.push_back({planner, info.name, units, seed});
    for (const auto& info : assets::builtinScenarios())
        for (const char* units : {"mm", "m"})
            runs.push_back({kArmsVariant, info.name, units, 1, info.rotationRequired ? kRotationArmsBudget : kBudget});
    return runs;
}

/// The built-in scene, in mm as generated or converted to metres (every length x 1e-3).
std::shared_ptr<Scene> sceneIn(const std::string& scenario, const std::string& units) {
    auto scene = std::make_shared<Scene>(*assets::makeScenario(scenario).scene);
    if (units == "m") {
        for (Part& part : scene->parts) part = assets::scaled(part, 1e-3);
        if (scene->penetrationTolerance) *scene->penetrationTolerance *= 1e-3;
        if (scene->derivedTolerance) *scene->derivedTolerance *= 1e-3;
        scene->units = "m";
    }
    return scene;
}

std::string exact(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

/// One run, in this process (the caller forks). The record, and the planner's counters for the coverage test.
json runOnce(const RunKey& key) {
    ompl::RNG::setSeed(key.seed);
    const ExtractionProblem problem = makeProblem(sceneIn(key.scenario, key.units), [&] {
        ProblemOptions o;
        o.rotation = assets::makeScenario(key.scenario).scene->rotationAllowed;
        return o;
    }());
    json record;
    record["start"] = static_cast<int>(problem.startStatus);
    if (problem.startStatus != StartStatus::Valid) return {{"record", record}};
    const bool arms = key.planner == kArmsVariant;
    ompl::base::PlannerPtr planner =
        plannerRegistry().create(arms ? "mabrrt" : key.planner, PlannerContext{problem.si, problem.scale, &problem});
    if (arms && !(planner->params().setParam("axis_probes", "0") && planner->params().setParam("reanchor", "1")))
        throw std::runtime_error("mabrrt has no parameter axis_probes or reanchor");
    planner->setProblemDefinition(problem.pdef);
    planner->setup();
    const std::uint64_t before = problem.checker->queryCount();
    const auto* checker = problem.checker.get();
    const ompl::base::PlannerTerminationCondition ptc(
        [=, budget = key.budget] { return checker->queryCount() - before >= budget; });
    problem.setStop([&ptc] { return ptc(); });
    const ompl::base::PlannerStatus status = planner->solve(ptc);
    problem.setStop({});
    ompl::base::PlannerData data(problem.si);
    planner->getPlannerData(data);
    record["status"] = status.asString();
    record["checks"] = checker->queryCount() - before;
    record["vertices"] = data.numVertices();
    record["edges"] = data.numEdges();
    record["fingerprint"] = planners::treeFingerprint(data, problem.si->getStateSpace());
    json path = json::array();
    if (status == ompl::base::PlannerStatus::EXACT_SOLUTION) {
        std::vector<double> reals;
        for (const auto* s : problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates()) {
            problem.si->getStateSpace()->copyToReals(reals, s);
            json state = json::array();
            for (double v : reals) state.push_back(exact(v));
            path.push_back(state);
        }
    }
    record["path"] = path;
    const auto* mab = dynamic_cast<const planners::MabRrt*>(planner.get());
    const auto& st = mab->stats();
    json counters = {{"iterations", mab->iterations()}, {"axis_probes", st.axisProbes}, {"slides", st.slides},
                     {"turn_probes", st.turnProbes},    {"end_probes", st.endProbes},    {"scan_pulls", st.turnScanPulls},
                     {"screw_steps", st.screwSteps},    {"reanchors", st.reanchors},     {"deferred", st.deferredProbes},
                     {"refine_checks", st.refineChecks}};
    for (std::size_t a = 0; a < planners::MabRrt::kArms; ++a) counters["arm" + std::to_string(a)] = mab->armPulls()[a];
    return {{"record", record}, {"counters", counters}};
}

/// Runs `key` in a forked child (a fresh OMPL seed generator, as a fresh `unbolt plan` process).
json runIsolated(const RunKey& key) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        std::string out;
        try {
            out = runOnce(key).dump();
        } catch (const std::exception& e) {
            out = json{{"error", e.what()}}.dump();
        }
        std::size_t done = 0;
        while (done < out.size()) {
            const ssize_t n = write(fds[1], out.data() + done, out.size() - done);
            if (n <= 0) break;
            done += static_cast<std::size_t>(n);
        }
        close(fds[1]);
        _exit(0);
    }
    close(fds[1]);
    std::string text;
    char buffer[65536];
    for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
    close(fds[0]);
    int wstatus = 0;
    waitpid(pid, &wstatus, 0);
    if (!WIFEXITED(wstatus) || text.empty()) return json{{"error", "the run's process failed"}};
    return json::parse(text);
}

/// Every run matches its record (or, with UNBOLT_WRITE_RECORDS, the records are written).
void expectTheRecords(const json& results) {
    json records = json::object();
    for (const auto& [name, result] : results.items()) {
        ASSERT_FALSE(result.contains("error")) << name << ": " << result.at("error");
        records[name] = result.at("record");
    }
    if (const char* out = std::getenv("UNBOLT_WRITE_RECORDS")) {
        std::ofstream(out) << records.dump(1) << "\n";
        std::printf("records written to %s\n", out);
        return;
    }
    std::ifstream in(kRecords);
    ASSERT_TRUE(in) << "missing " << kRecords;
    const json expected = json::parse(in);
    EXPECT_EQ(expected.size(), records.size());
    for (const auto& [name, record] : records.items()) {
        ASSERT_TRUE(expected.contains(name)) << name << " has no record";
        for (const char* field : {"start", "status", "checks", "vertices", "edges", "fingerprint", "path"})
            EXPECT_EQ(expected.at(name).value(field, json()), record.value(field, json())) << name << ": " << field;
    }
}

/// The records are worth something only if the runs exercise every part of the planner.
void expectEveryExtensionRan(const json& results) {
    json total = json::object();
    std::size_t solved = 0, unsolved = 0;
    for (const auto& [name, result] : results.items()) {
        if (!result.contains("counters")) continue;
        for (const auto& [counter, value] : result.at("counters").items())
                total[counter] = total.value(counter, std::size_t{0}) + value.get<std::size_t>();
        (result.at("record").at("status") == "Exact solution" ? solved : unsolved) += 1;
    }
    for (const char* counter : {"iterations", "axis_probes", "slides", "turn_probes", "end_probes", "scan_pulls",
                                "screw_steps", "deferred", "refine_checks", "reanchors", "arm0", "arm1", "arm2", "arm3",
                                "arm4", "arm5"})
        EXPECT_GT(total.value(counter, std::size_t{0}), 0u) << counter << " never ran";
    EXPECT_GT(solved, 0u);
    EXPECT_GT(unsolved, 0u);
}

/// mabrrt-paper is the core alone: no run of it probes, walks, scans or pulls an extension arm.
void expectPaperRunsUseTheCoreOnly(const json& results) {
    for (const auto& [name, result] : results.items()) {
        if (name.rfind("mabrrt-paper/", 0) != 0 || !result.contains("counters")) continue;
        const json& c = result.at("counters");
        for (const char* counter : {"axis_probes", "slides", "turn_probes", "end_probes", "scan_pulls", "screw_steps",
                                    "reanchors", "arm3", "arm4", "arm5"})
            EXPECT_EQ(c.at(counter).get<std::size_t>(), 0u) << name << ": " << counter;
    }
}

// One test (the runs take seconds; ctest runs each test in its own process).
TEST(MabRrtRecords, EveryRunMatchesItsRecordAndTheRunsCoverEveryExtension) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    json results = json::object();
    for (const RunKey& key : allRuns()) results[key.name()] = runIsolated(key);
    expectTheRecords(results);
    expectEveryExtensionRan(results);
    expectPaperRunsUseTheCoreOnly(results);
}

}  // namespace
}  // namespace unbolt
