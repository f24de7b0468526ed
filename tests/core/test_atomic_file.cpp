// Durable outputs: a writer killed mid-way never leaves a half-written file where a reader expects one.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/AtomicFile.h"
#include "core/Errors.h"
#include "tests/core/TestGeometry.h"

using namespace unbolt;
namespace fs = std::filesystem;

namespace {
std::string readAll(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
// A recognisable whole file: `n` lines "k\n" ending with "end\n".
std::string content(int version, int n) {
    std::string s;
    for (int i = 0; i < n; ++i) s += std::to_string(version) + "\n";
    return s + "end\n";
}
}  // namespace

TEST(AtomicFile, KilledWriterLeavesTheOldOrTheNewFileWhole) {
    const fs::path dir = test::freshDir("atomic-kill");
    const fs::path target = dir / "result.json";
    writeFileAtomic(target, content(0, 1000));
    for (int round = 0; round < 5; ++round) {
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            for (int v = 1;; ++v) writeFileAtomic(target, content(v, 200000));  // ~1.4 MB per write
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(30 + 17 * round));
        ::kill(child, SIGKILL);
        int status = 0;
        ::waitpid(child, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status));
        const std::string text = readAll(target);
        ASSERT_GE(text.size(), 4u);
        EXPECT_EQ(text.substr(text.size() - 4), "end\n") << "round " << round << ": a partial file is in place";
        const std::string first = text.substr(0, text.find('\n'));
        EXPECT_EQ(text, content(std::stoi(first), first == "0" ? 1000 : 200000));
    }
}

TEST(AtomicFile, AppendedLinesSurviveAndErrorsNameTheFile) {
    const fs::path dir = test::freshDir("atomic-append");
    appendLineDurable(dir / "runs.csv", "a,1");
    appendLineDurable(dir / "runs.csv", "b,2");
    EXPECT_EQ(readAll(dir / "runs.csv"), "a,1\nb,2\n");
    try {
        writeFileAtomic("/proc/unbolt-cannot-write/x.json", "{}");
        FAIL() << "write into /proc accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/proc/unbolt-cannot-write/x.json"), std::string::npos);
    }
}
