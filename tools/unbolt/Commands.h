#pragma once
// The `unbolt` subcommands. Each returns the process exit code: 0 success, 1 failed to solve,
// 2 bad input (InputError is caught in main and turned into one line on stderr).
#include <optional>
#include <string>
#include <vector>

namespace unbolt::cli {

int runScenarios(const std::vector<std::string>& args);
int runInfo(const std::vector<std::string>& args);
int runExport(const std::vector<std::string>& args);
int runPlan(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);
/// `bench --sequence LIST`: whole disassemblies (BenchSequence.cpp).
int runBenchSequence(const std::vector<std::string>& args);
int runBenchMerge(const std::vector<std::string>& args);
int runRender(const std::vector<std::string>& args);
int runReplay(const std::vector<std::string>& args);
/// `replay --sequence FILE`: every step of a sequence.json (CmdReplaySequence.cpp).
int runReplaySequence(const std::vector<std::string>& args);
int runView(const std::vector<std::string>& args);
int runReport(const std::vector<std::string>& args);
/// Removes and returns a leading argument that is not an option (the DIR of `view DIR`, `report BENCH_DIR`).
std::optional<std::string> takeFolderArgument(std::vector<std::string>& argv);
int runDisassemble(const std::vector<std::string>& args);

}  // namespace unbolt::cli
