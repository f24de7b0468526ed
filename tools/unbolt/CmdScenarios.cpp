#include <cstdio>
#include <nlohmann/json.hpp>

#include "assets/Scenarios.h"
#include "registry/PlannerRegistry.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/Commands.h"

namespace unbolt::cli {

int runScenarios(const std::vector<std::string>& argv) {
    Args args(argv, {}, {"planners", "json", "puzzles"});
    if (args.help()) {
        std::printf(
            "usage: unbolt scenarios [--planners] [--json]\n\n"
            "Lists the built-in scenarios (name, default clearance, maximum clearance, whether the extraction\n"
            "needs rotation, summary), or with --planners the registered planners. A scenario that needs\n"
            "rotation is planned in SE(3) by `plan` and `bench` (`--rotation` does the same for any scene).\n\n"
            "  --json      one JSON array: [{\"name\", \"clearance\", \"max_clearance\", \"rotation_required\",\n"
            "              \"description\"}, ...] (clearances in mm); with --planners [{\"name\", \"description\"}]\n"
            "  --puzzles   the twisting puzzles instead (a family apart: `bench --scenarios all` leaves them out,\n"
            "              `--scenarios puzzles` runs them; each also gives its \"tightest_clearance\")\n");
        return 0;
    }
    const bool json = args.flag("json");
    if (args.flag("planners")) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& e : plannerRegistry().entries()) {
            if (json)
                out.push_back({{"name", e.name}, {"description", e.description}});
            else
                std::printf("%-14s %s\n", e.name.c_str(), e.description.c_str());
        }
        if (json) std::printf("%s\n", out.dump(2).c_str());
        return 0;
    }
    nlohmann::json out = nlohmann::json::array();
    const bool puzzles = args.flag("puzzles");
    for (const auto& s : puzzles ? assets::puzzleScenarios() : assets::builtinScenarios()) {
        if (json) {
            out.push_back({{"name", s.name},
                           {"clearance", s.defaultClearance},
                           {"max_clearance", s.maxClearance},
                           {"rotation_required", s.rotationRequired},
                           {"description", s.summary}});
            if (puzzles) out.back()["tightest_clearance"] = s.tightestClearance;
        } else
            std::printf("%-14s clearance %.3g mm (max %.3g)%s  %s\n", s.name.c_str(), s.defaultClearance,
                        s.maxClearance, s.rotationRequired ? "  [SE(3)]" : "", s.summary.c_str());
    }
    if (json) std::printf("%s\n", out.dump(2).c_str());
    return 0;
}

}  // namespace unbolt::cli
