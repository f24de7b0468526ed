#include <cstdio>

#include "assets/Scenarios.h"
#include "baselines/PlannerRegistry.h"
#include "tools/unbolt/Args.h"
#include "tools/unbolt/Commands.h"

namespace unbolt::cli {

int runScenarios(const std::vector<std::string>& argv) {
    Args args(argv, {}, {"planners"});
    if (args.help()) {
        std::printf(
            "usage: unbolt scenarios [--planners]\n\n"
            "Lists the built-in scenarios (name, default clearance, summary), or with --planners the\n"
            "registered planners.\n");
        return 0;
    }
    if (args.flag("planners")) {
        for (const auto& e : plannerRegistry().entries()) std::printf("%-14s %s\n", e.name.c_str(), e.description.c_str());
        return 0;
    }
    for (const auto& s : assets::builtinScenarios())
        std::printf("%-14s clearance %.3g mm (max %.3g)  %s\n", s.name.c_str(), s.defaultClearance, s.maxClearance,
                    s.summary.c_str());
    return 0;
}

}  // namespace unbolt::cli
