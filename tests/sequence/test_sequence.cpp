// Whole disassembly: the sequence planners find the orders the assemblies force, a blocked part names its
// blocker, the parts' pieces are built once, and bad assemblies are clear errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "assets/Assemblies.h"
#include "assets/Primitives.h"
#include "core/Errors.h"
#include "sequence/SequencePlanner.h"

#include <ompl/util/Console.h>

namespace {

/// The part planners' own info lines stay out of the test log.
const bool kQuiet = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
}();

using namespace unbolt;
using sequence::MultiPartAssembly;

MultiPartAssembly builtin(const std::string& name) {
    return sequence::prepareAssembly(assets::makeAssembly(name).scene, {}, false, name);
}

sequence::SequenceOptions fast(const std::string& planner = "batch") {
    sequence::SequenceOptions o;
    o.sequencePlanner = planner;
    o.slice = 0.1;
    o.timeLimit = 120;
    o.seed = 3;
    return o;
}

std::vector<std::string> order(const MultiPartAssembly& a, const sequence::SequenceResult& r) {
    std::vector<std::string> out;
    for (const auto& s : r.steps) out.push_back(a.name(s.part));
    return out;
}

const sequence::Step& stepOf(const MultiPartAssembly& a, const sequence::SequenceResult& r, const std::string& part) {
    for (const auto& s : r.steps)
        if (a.name(s.part) == part) return s;
    throw std::runtime_error("no step for " + part);
}

const std::vector<std::string> kBoxesOrder = {"lid-0", "lid-1", "lid-2", "box-2", "box-1"};

TEST(Sequence, NestedBoxesComeOutInTheForcedOrder) {
    const MultiPartAssembly a = builtin("nested-boxes");
    const sequence::SequenceResult r = sequence::planSequence(a, fast());
    ASSERT_TRUE(r.success) << r.status;
    EXPECT_EQ(kBoxesOrder, order(a, r));
    EXPECT_EQ(std::vector<std::string>{"box-0"}, std::vector<std::string>{a.name(r.remaining.at(0))});
    for (std::size_t k = 0; k < r.steps.size(); ++k) {
        const sequence::Step& s = r.steps[k];
        EXPECT_TRUE(s.result.triangles.valid && s.result.triangles.endsInGoal) << a.name(s.part);
        EXPECT_EQ(a.size() - 1 - k, s.present.size()) << "step " << k << ": the parts present besides it";
    }
}

TEST(Sequence, ABlockedPartListsItsBlocker) {
    const MultiPartAssembly a = builtin("nested-boxes");
    const sequence::SequenceResult r = sequence::planSequence(a, fast());
    ASSERT_TRUE(r.success);
    const auto& lid1 = stepOf(a, r, "lid-1").blockedBy;
    EXPECT_NE(lid1.end(), std::find_if(lid1.begin(), lid1.end(), [&](std::size_t p) { return a.name(p) == "lid-0"; }));
    EXPECT_TRUE(stepOf(a, r, "lid-0").blockedBy.empty());  // free from the start
    // A part whose every pull is blocked waits for a blocker instead of being planned: each lid and box is tried
    // once, when the part above it is out, and comes out by a straight pull.
    EXPECT_EQ(5u, r.attempts.size());
    for (const auto& t : r.attempts) EXPECT_TRUE(t.solved) << a.name(t.part);
    EXPECT_EQ(static_cast<int>(kBoxesOrder.size()), r.rounds);
}

TEST(Sequence, OnlyTheBurrsKeyComesOutInTheFirstRound) {
    const MultiPartAssembly a = builtin("burr");
    const sequence::SequenceResult r = sequence::planSequence(a, fast());
    ASSERT_FALSE(r.steps.empty());
    EXPECT_EQ("key", a.name(r.steps.front().part));
    for (std::size_t k = 1; k < r.steps.size(); ++k) EXPECT_GT(r.steps[k].round, 1) << a.name(r.steps[k].part);
    EXPECT_TRUE(r.success) << r.status;
    EXPECT_EQ(5u, r.steps.size());  // the sixth piece is what is left
}

TEST(Sequence, PiecesAreBuiltOnceAndReused) {
    const MultiPartAssembly a = builtin("nested-boxes");
    // A step's scene holds the parts as built: same pieces, the removed part absent.
    const auto scene = sequence::subScene(*a.scene, 2, {0, 3, 5});
    ASSERT_EQ(4u, scene->parts.size());
    EXPECT_EQ(a.name(2), scene->parts[0].name);
    const std::vector<std::size_t> kept = {2, 0, 3, 5};
    for (std::size_t k = 0; k < kept.size(); ++k) {
        const Part& built = a.scene->parts[kept[k]];
        ASSERT_EQ(built.pieces.size(), scene->parts[k].pieces.size());
        for (std::size_t i = 0; i < built.pieces.size(); ++i)
            EXPECT_EQ(built.pieces[i].points, scene->parts[k].pieces[i].points);
    }
    // The pair structures of the blocking analysis: built once per pair, not again when parts leave.
    sequence::BlockingAnalysis blocking(a);
    std::vector<bool> present(a.size(), true);
    blocking.analyse(3, present);
    const std::size_t built = blocking.structuresBuilt();
    EXPECT_GT(built, 0u);
    blocking.analyse(3, present);
    EXPECT_EQ(built, blocking.structuresBuilt());
    present[1] = false;  // lid-0 out
    blocking.analyse(3, present);
    EXPECT_EQ(built, blocking.structuresBuilt());
    const sequence::SequenceResult r = sequence::planSequence(a, fast());
    EXPECT_LE(r.structuresBuilt, a.size() * (a.size() - 1));
}

TEST(Sequence, WorkerProcessesGiveTheSameSequence) {
    const MultiPartAssembly a = builtin("flange");
    sequence::SequenceOptions o = fast();
    const sequence::SequenceResult one = sequence::planSequence(a, o);
    o.jobs = 2;
    const sequence::SequenceResult two = sequence::planSequence(a, o);
    ASSERT_TRUE(one.success && two.success);
    EXPECT_EQ(order(a, one), order(a, two));
    EXPECT_EQ("gasket", order(a, one).back());
    EXPECT_EQ("flange", order(a, one)[8]);
    ASSERT_EQ(one.steps.size(), two.steps.size());
    for (std::size_t k = 0; k < one.steps.size(); ++k)
        EXPECT_EQ(one.steps[k].result.path.back().translation, two.steps[k].result.path.back().translation);
}

TEST(Sequence, AssembleThemAllBaselinesFindTheForcedOrder) {
    const MultiPartAssembly a = builtin("nested-boxes");
    for (const char* planner : {"queue", "prog-queue", "random"}) {
        SCOPED_TRACE(planner);
        const sequence::SequenceResult r = sequence::planSequence(a, fast(planner));
        // random may run into Assemble-Them-All's cap of N (N + 1) / 2 - 1 tries; what it took out is in order.
        const std::vector<std::string> got = order(a, r);
        ASSERT_LE(got.size(), kBoxesOrder.size());
        EXPECT_TRUE(std::equal(got.begin(), got.end(), kBoxesOrder.begin()));
        if (std::string(planner) != "random") {
            EXPECT_TRUE(r.success) << r.status;
        }
        EXPECT_EQ(r.success ? "success" : "trials", r.status);
        EXPECT_GE(r.attempts.size(), got.size());
        for (const auto& s : r.steps) EXPECT_NE("straight-pull", s.result.method);  // the part planner only
    }
}

TEST(Sequence, ClearErrors) {
    // One part only.
    auto single = std::make_shared<Scene>(*assets::makeAssembly("nested-boxes").scene);
    single->parts.resize(1);
    single->fixedParts.clear();
    EXPECT_THROW(sequence::prepareAssembly(single), InputError);
    // An unknown fixed name.
    auto unknown = std::make_shared<Scene>(*assets::makeAssembly("nested-boxes").scene);
    unknown->fixedParts = {"no-such-part"};
    try {
        sequence::prepareAssembly(unknown);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string::npos, std::string(e.what()).find("no-such-part"));
    }
    // Two parts that overlap at the assembled pose: named both.
    auto overlap = std::make_shared<Scene>(*assets::makeAssembly("nested-boxes").scene);
    overlap->parts[5] = assets::transformed(overlap->parts[5], assets::translation(assets::Vec3(0, 0, -5)));
    try {
        sequence::planSequence(sequence::prepareAssembly(overlap), fast());
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(std::string::npos, what.find("already overlap")) << what;
        EXPECT_NE(std::string::npos, what.find(overlap->parts[5].name)) << what;
    }
    EXPECT_THROW(sequence::planSequence(builtin("nested-boxes"), fast("no-such")), InputError);
    // A folder with one part, and a "fixed" name that is no file of it.
    const auto dir = std::filesystem::temp_directory_path() / "unbolt-test-sequence-errors";
    std::filesystem::remove_all(dir);
    exportAssembly(*assets::makeAssembly("stack-2").scene, dir);
    LoadOptions load;
    load.cacheNextToMesh = false;
    { std::ofstream(dir / "scenario.json") << R"({"fixed": ["7.obj"]})"; }
    EXPECT_THROW(sequence::loadMultiPartAssembly(dir, load), InputError);
    std::filesystem::remove(dir / "1.obj");
    try {
        sequence::loadMultiPartAssembly(dir, load);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string::npos, std::string(e.what()).find("one part")) << e.what();
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
