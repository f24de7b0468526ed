#include "tools/unbolt/CmdRenderCaption.h"

#include <sstream>

#include "assets/Scenarios.h"

namespace unbolt::cli {

std::vector<std::string> renderCaption(const Args& args, const LoadedScene& loaded, const nlohmann::json* result) {
    const std::string& units = loaded.scene->units;
    std::ostringstream scene;
    scene.precision(4);
    const std::string& name = loaded.scene->name;
    if (!args.has("scenario") && !name.empty() && name != loaded.label)
        scene << name << " (" << loaded.label << ")";  // a folder's scenario.json name, then the folder
    else
        scene << loaded.label;
    if (const auto name = args.get("scenario")) {
        const assets::ScenarioInfo* info = assets::findScenario(*name);
        const double clearance = args.has("clearance") ? args.number("clearance", 0.0, -1e300, 1e300)
                                                       : (info ? info->defaultClearance : 0.0);
        if (clearance > 0) scene << ", clearance " << clearance << " mm";
    }
    std::vector<std::string> lines = {scene.str()};
    if (!result || !result->is_object() || !result->contains("planner")) return lines;
    const nlohmann::json& r = *result;
    std::ostringstream plan;
    plan.precision(4);
    plan << r.value("planner", std::string("?")) << ": "
         << (r.value("solved", false) ? "solved" : "not solved (" + r.value("status", std::string("?")) + ")");
    if (r.contains("time_s")) plan << " in " << readableSeconds(r["time_s"].get<double>());
    if (r.contains("min_clearance") && r["min_clearance"].contains("distance")) {
        const nlohmann::json& c = r["min_clearance"];
        plan << ", path clearance " << (c.value("at_least", false) ? "at least " : "")
             << c["distance"].get<double>() << " " << units;
    }
    lines.push_back(plan.str());
    return lines;
}

}  // namespace unbolt::cli
