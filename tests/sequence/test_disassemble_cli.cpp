// `unbolt disassemble` end to end: sequence.json and a path.csv per step, replay verdicts, clear errors (exit 2).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

struct CliRun {
    int code = -1;
    std::string output;
};

CliRun unbolt(const std::string& args) {
    const std::string cmd = std::string(UNBOLT_BINARY_DIR) + "/tools/unbolt " + args + " 2>&1";
    CliRun r;
    FILE* pipe = ::popen(cmd.c_str(), "r");
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
    const int status = ::pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("unbolt-test-disassemble-" + name);
    fs::remove_all(dir);
    return dir;
}

TEST(DisassembleCli, WritesTheSequenceAndEveryStepsPathAndReplaysThem) {
    const fs::path folder = scratch("folder"), out = scratch("out");
    ASSERT_EQ(0, unbolt("disassemble --builtin stack-5 --export " + folder.string()).code);
    const CliRun r = unbolt("disassemble --assembly " + folder.string() + " --out " + out.string() + " --replay --seed 4");
    ASSERT_EQ(0, r.code) << r.output;
    EXPECT_NE(std::string::npos, r.output.find("round 1:")) << "progress on stderr: " << r.output;
    std::ifstream in(out / "sequence.json");
    const nlohmann::json doc = nlohmann::json::parse(in);
    EXPECT_TRUE(doc["success"].get<bool>());
    EXPECT_TRUE(doc["replay_physical"].get<bool>());
    // plate-0 p-1 b-1 p-2 b-2 exported as 0..4.obj: top down, bolt before its plate.
    EXPECT_EQ((std::vector<std::string>{"4.obj", "3.obj", "2.obj", "1.obj"}), doc["order"].get<std::vector<std::string>>());
    for (const auto& step : doc["steps"]) {
        EXPECT_TRUE(fs::exists(out / step["path_csv"].get<std::string>())) << step["path_csv"];
        EXPECT_TRUE(step["triangle_check"]["valid"].get<bool>());
        EXPECT_TRUE(step["replay"]["physical"].get<bool>());
        EXPECT_EQ(3u, step["rotation_center"].size());
    }
    fs::remove_all(folder);
    fs::remove_all(out);
}

TEST(DisassembleCli, TheViewerOpensTheOutputOfABuiltIn) {
    // A --builtin sequence names its assembly, not a folder: `unbolt view` must rebuild that scene.
    const fs::path out = scratch("builtin-view");
    ASSERT_EQ(0, unbolt("disassemble --builtin nested-boxes --out " + out.string()).code);
    const CliRun view = unbolt("view " + out.string());
    ASSERT_EQ(0, view.code) << view.output;
    EXPECT_TRUE(fs::exists(out / "view.html"));
    const CliRun unknown = unbolt("view " + out.string() + " --assembly " + (out / "no-such-folder").string());
    EXPECT_EQ(2, unknown.code) << unknown.output;
    fs::remove_all(out);
}

nlohmann::json readJson(const fs::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

void writeJson(const fs::path& file, const nlohmann::json& doc) { std::ofstream(file) << doc.dump(2); }

TEST(ReplaySequenceCli, ReplaysEveryStepOfASequenceFileOnItsFolder) {
    const fs::path folder = scratch("replay-folder"), out = scratch("replay-out"), rep = scratch("replay-rep");
    ASSERT_EQ(0, unbolt("disassemble --builtin stack-4 --export " + folder.string()).code);
    ASSERT_EQ(0, unbolt("disassemble --assembly " + folder.string() + " --out " + out.string()).code);
    const CliRun r = unbolt("replay --sequence " + out.string() + " --out " + rep.string());  // the folder it names
    ASSERT_EQ(0, r.code) << r.output;
    EXPECT_NE(std::string::npos, r.output.find("every step PHYSICAL")) << r.output;
    const nlohmann::json doc = readJson(rep / "replay.json");
    EXPECT_TRUE(doc["replay_physical"].get<bool>());
    EXPECT_EQ(3u, doc["steps"].size());
    // The first step's part pulled down through the parts under it instead: not physical.
    nlohmann::json seq = readJson(out / "sequence.json");
    auto& last = seq["steps"][0]["path"].back();
    last = {last[0], last[1], -last[2].get<double>()};
    writeJson(out / "sequence.json", seq);
    const CliRun down = unbolt("replay --sequence " + (out / "sequence.json").string());
    EXPECT_EQ(1, down.code) << down.output;
    EXPECT_NE(std::string::npos, down.output.find("step 1       3.obj            NOT PHYSICAL")) << down.output;
    fs::remove_all(folder);
    fs::remove_all(out);
    fs::remove_all(rep);
}

TEST(ReplaySequenceCli, ABadSequenceFileIsAClearError) {
    const fs::path dir = scratch("replay-bad");
    fs::create_directories(dir);
    const CliRun missing = unbolt("replay --sequence " + (dir / "none.json").string());
    EXPECT_EQ(2, missing.code);
    EXPECT_NE(std::string::npos, missing.output.find("does not exist")) << missing.output;
    std::ofstream(dir / "text.json") << "not json";
    EXPECT_NE(std::string::npos, unbolt("replay --sequence " + (dir / "text.json").string()).output.find("is not JSON"));
    const nlohmann::json good = {{"assembly", "stack-3"},
                                 {"state_space", "R3"},
                                 {"steps", {{{"part", "plate-1"}, {"present", {"plate-0", "bolt-1"}}, {"path", {{0, 0, 0}}}}}}};
    nlohmann::json shortPose = good, unknownPart = good, noSteps = good;
    shortPose["steps"][0]["path"] = {{0, 0}};
    unknownPart["steps"][0]["part"] = "plate-9";
    noSteps["steps"] = nlohmann::json::array();
    const std::vector<std::pair<nlohmann::json, std::string>> cases = {
        {shortPose, "steps[0].path[0]: must be [x, y, z]"},
        {unknownPart, "names plate-9, which is not a part of stack-3"},
        {noSteps, "steps: is empty"}};
    for (const auto& [doc, message] : cases) {
        writeJson(dir / "bad.json", doc);
        const CliRun r = unbolt("replay --sequence " + (dir / "bad.json").string());
        EXPECT_EQ(2, r.code) << r.output;
        EXPECT_NE(std::string::npos, r.output.find(message)) << r.output;
    }
    fs::remove_all(dir);
}

std::vector<std::string> lines(const fs::path& file) {
    std::vector<std::string> out;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

TEST(BenchSequenceCli, OneRowPerRunResumedAfterALineCutShort) {
    const fs::path out = scratch("bench-sequence");
    const std::string cmd = "bench --sequence batch --assemblies stack-3 --planners bfs --runs 2 --time-limit 60 --out " +
                            out.string();
    const CliRun first = unbolt(cmd);
    ASSERT_EQ(0, first.code) << first.output;
    std::vector<std::string> rows = lines(out / "sequences.csv");
    ASSERT_EQ(3u, rows.size());  // header and two runs
    EXPECT_EQ(0u, rows[1].rfind("stack-3,batch,bfs,0,", 0)) << rows[1];
    EXPECT_NE(std::string::npos, rows[1].find(",1,success,")) << rows[1];
    EXPECT_TRUE(fs::exists(out / "stack-3.sequence.log"));
    // A kill mid-line: that run is run again, the other is not.
    const std::string cut = rows[0] + "\n" + rows[1] + "\n" + rows[2].substr(0, rows[2].size() / 2);
    std::ofstream(out / "sequences.csv") << cut;
    const CliRun again = unbolt(cmd);
    ASSERT_EQ(0, again.code) << again.output;
    EXPECT_NE(std::string::npos, again.output.find("1 done before, 1 to run")) << again.output;
    rows = lines(out / "sequences.csv");
    ASSERT_EQ(3u, rows.size());
    EXPECT_EQ(0u, rows[2].rfind("stack-3,batch,bfs,1,", 0)) << rows[2];
    const CliRun unknown = unbolt("bench --sequence nope --assemblies stack-3 --planners bfs --out " + out.string());
    EXPECT_EQ(2, unknown.code);
    EXPECT_NE(std::string::npos, unknown.output.find("known: batch")) << unknown.output;
    fs::remove_all(out);
}

TEST(DisassembleCli, HelpAndErrors) {
    EXPECT_EQ(0, unbolt("disassemble --help").code);
    EXPECT_NE(std::string::npos, unbolt("disassemble --list").output.find("prog-queue"));
    const CliRun noSource = unbolt("disassemble --out /tmp/x");
    EXPECT_EQ(2, noSource.code);
    const CliRun badSequence = unbolt("disassemble --builtin burr --sequence nope --out /tmp/x");
    EXPECT_EQ(2, badSequence.code);
    EXPECT_NE(std::string::npos, badSequence.output.find("known: batch")) << badSequence.output;
    // A folder with one part.
    const fs::path folder = scratch("single");
    ASSERT_EQ(0, unbolt("disassemble --builtin stack-2 --export " + folder.string()).code);
    fs::remove(folder / "1.obj");
    const CliRun single = unbolt("disassemble --assembly " + folder.string() + " --out /tmp/x");
    EXPECT_EQ(2, single.code);
    EXPECT_NE(std::string::npos, single.output.find("one part only")) << single.output;
    fs::remove_all(folder);
}

}  // namespace
