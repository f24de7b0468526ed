// unbolt: plan how to pull a part out of an assembly through sub-millimetre clearances.
#include <ompl/util/Console.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "core/Errors.h"
#include "tools/unbolt/Commands.h"
#include "unbolt/Version.h"

namespace {
const char* kUsage =
    "usage: unbolt COMMAND [options]   (unbolt COMMAND --help for its options)\n\n"
    "commands:\n"
    "  scenarios   list the built-in scenarios (--planners: the planners)\n"
    "  info        load an assembly, check the start, print the scene summary\n"
    "  plan        plan an extraction, re-validate it, write result.json and path.csv\n"
    "  export      write a scenario in the Assemble-Them-All folder layout\n"
    "  bench       run scenarios x planners x runs, resumable; OMPL benchmark logs and runs.csv\n"
    "              (--slurm: as one Slurm job array, a task per shard, and a merge job)\n"
    "  bench-merge combine the outputs of sharded benches\n"
    "  render      headless PNG renders of the start and end states (and frames along a path)\n"
    "  replay      drive a saved path in the Bullet simulation: followed, penetration, separated\n"
    "  view        view.html: a plan or disassembly in the browser (self-contained, three.js)\n"
    "  report      report.html: a bench's charts and tables in the browser (self-contained)\n"
    "  disassemble plan the whole disassembly of a multi-part assembly: order and each part's path\n\n"
    "global options (before or after the command): --log-level trace|debug|info|warn|error|off\n"
    "unbolt --version prints the version\n";

const char* kLevels = "trace, debug, info, warn, error, off";

/// The spdlog level of one of kLevels, or nothing for any other word.
std::optional<spdlog::level::level_enum> logLevel(const std::string& name) {
    const std::pair<const char*, spdlog::level::level_enum> levels[] = {
        {"trace", spdlog::level::trace}, {"debug", spdlog::level::debug}, {"info", spdlog::level::info},
        {"warn", spdlog::level::warn},   {"error", spdlog::level::err},   {"off", spdlog::level::off}};
    for (const auto& [word, level] : levels)
        if (name == word) return level;
    return std::nullopt;
}
}

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    spdlog::set_level(spdlog::level::warn);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    spdlog::set_pattern("[%l] %v");
    // --log-level LEVEL or --log-level=LEVEL, before or after the command.
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string value;
        std::size_t taken = 1;
        if (args[i] == "--log-level") {
            if (i + 1 >= args.size()) {
                std::fprintf(stderr, "unbolt: error: --log-level: needs a value: %s\n", kLevels);
                return 2;
            }
            value = args[i + 1];
            taken = 2;
        } else if (args[i].rfind("--log-level=", 0) == 0) {
            value = args[i].substr(std::string("--log-level=").size());
        } else {
            continue;
        }
        const auto level = logLevel(value);
        if (!level) {
            std::fprintf(stderr, "unbolt: error: --log-level: unknown level \"%s\"; the levels are %s\n",
                         value.c_str(), kLevels);
            return 2;
        }
        spdlog::set_level(*level);
        // OMPL's own messages follow the same level.
        ompl::msg::setLogLevel(*level <= spdlog::level::debug  ? ompl::msg::LOG_DEBUG
                               : *level == spdlog::level::info ? ompl::msg::LOG_INFO
                               : *level == spdlog::level::warn ? ompl::msg::LOG_WARN
                               : *level == spdlog::level::off  ? ompl::msg::LOG_NONE
                                                               : ompl::msg::LOG_ERROR);
        args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i + taken));
        break;
    }
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::printf("%s", kUsage);
        return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version") {
        std::printf("unbolt %s\n", UNBOLT_VERSION);
        return 0;
    }
    const std::string command = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    try {
        if (command == "scenarios") return unbolt::cli::runScenarios(rest);
        if (command == "info") return unbolt::cli::runInfo(rest);
        if (command == "plan") return unbolt::cli::runPlan(rest);
        if (command == "export") return unbolt::cli::runExport(rest);
        if (command == "bench") return unbolt::cli::runBench(rest);
        if (command == "bench-merge") return unbolt::cli::runBenchMerge(rest);
        if (command == "render") return unbolt::cli::runRender(rest);
        if (command == "replay") return unbolt::cli::runReplay(rest);
        if (command == "view") return unbolt::cli::runView(rest);
        if (command == "report") return unbolt::cli::runReport(rest);
        if (command == "disassemble") return unbolt::cli::runDisassemble(rest);
        std::fprintf(stderr, "unbolt: unknown command \"%s\"; commands: scenarios, info, plan, export, bench, bench-merge, render, replay, view, report, disassemble\n",
                     command.c_str());
        return 2;
    } catch (const unbolt::InputError& e) {
        std::fprintf(stderr, "unbolt %s: error: %s\n", command.c_str(), e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "unbolt %s: internal error: %s\n", command.c_str(), e.what());
        return 3;
    }
}
