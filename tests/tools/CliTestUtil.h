#pragma once
// Helpers of the end-to-end tests that run the `unbolt` binary.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace unbolt::test {

struct CliRun {
    int code = -1;
    std::string output;  // stdout + stderr
};

inline std::string unboltBinary() { return std::string(UNBOLT_BINARY_DIR) + "/tools/unbolt"; }

/// Runs a shell command, returns its exit code and combined output.
inline CliRun runShell(const std::string& command) {
    CliRun r;
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    std::array<char, 4096> buf{};
    while (pipe && std::fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
    const int status = pipe ? ::pclose(pipe) : -1;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline CliRun runUnbolt(const std::string& args) { return runShell(unboltBinary() + " " + args); }

inline std::filesystem::path tempDir(const std::string& name) {
    std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("unbolt-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    return d;
}

inline std::string readText(const std::filesystem::path& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// A GoogleTest parameter name for a scenario or planner name ('-' is not allowed there).
inline std::string paramName(std::string name) {
    for (char& c : name)
        if (c == '-') c = '_';
    return name;
}

/// The data lines of a runs.csv (no header, no empty lines).
inline std::vector<std::string> dataLines(const std::filesystem::path& csv) {
    std::vector<std::string> out;
    std::istringstream in(readText(csv));
    std::string line;
    while (std::getline(in, line))
        if (!line.empty() && line.rfind("scenario,", 0) != 0) out.push_back(line);
    return out;
}

}  // namespace unbolt::test
