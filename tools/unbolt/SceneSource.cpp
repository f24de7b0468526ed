#include "tools/unbolt/SceneSource.h"

#include "assets/Scenarios.h"
#include "core/AssemblyFolder.h"
#include "core/Errors.h"
#include "tools/unbolt/OmplAppCli.h"

namespace unbolt::cli {

const std::set<std::string> kSceneOptions = {"scenario", "assembly", "problem", "clearance", "penetration-tolerance",
                                             "hacd-concavity", "goal-tolerance"};
const std::set<std::string> kSceneFlags = {"rotation", "adaptive-tolerance"};
const char* kSceneHelp =
    "  --scenario NAME              a built-in scenario (see `unbolt scenarios`)\n"
    "  --clearance MM               its clearance (default: the scenario's)\n"
    "  --assembly DIR               an Assemble-Them-All folder (0.obj moves, 1.obj ... fixed)\n"
    "  --problem FILE.cfg           an OMPL.app problem (robot and world meshes, start, goal, volume)\n"
    "  --goal-tolerance D           how close a path must end to a goal pose (.cfg, scenario.json \"goal\", --insert),\n"
    "                               in OMPL's state distance (default: the problem's, else OMPL's: machine epsilon)\n"
    "  --hacd-concavity F           HACD concavity for non-convex meshes, fraction of the part size (0.002)\n"
    "  --rotation                   plan in SE(3) instead of translation-only R^3\n"
    "  --penetration-tolerance T    allowed penetration depth, scene units (default: the scene's; for an assembly\n"
    "                               without one, 0.095 of its clearance (a tenth less a 5 % margin): half the\n"
    "                               smallest free play of the part at the start along 160 probed directions (80\n"
    "                               axes, both ways), in [1e-7 L, 1e-3 L]; `info` says it)\n"
    "  --adaptive-tolerance         tolerance = start depth + 1e-3 L (for CAD starts that overlap); the summary's\n"
    "                               tolerance line names this rule and the start depth\n";

namespace {
std::optional<double> clearanceOption(const Args& args) {
    if (args.has("clearance")) return args.number("clearance", 0.0, -1e300, 1e300);
    return std::nullopt;
}
}  // namespace

std::vector<Pose> referencePoses(const Args& args) {
    const auto scenario = args.get("scenario");
    if (!scenario) throw InputError("--scenario", "missing", "only built-in scenarios have a reference path");
    return assets::makeScenario(*scenario, clearanceOption(args)).referencePoses;
}

LoadedScene loadScene(const Args& args) {
    const auto scenario = args.get("scenario");
    const auto assembly = args.get("assembly");
    const auto problem = args.get("problem");
    if ((scenario ? 1 : 0) + (assembly ? 1 : 0) + (problem ? 1 : 0) > 1)
        throw InputError("--scenario/--assembly/--problem", "give one of them, not more");
    if (!scenario && !assembly && !problem)
        throw InputError("--scenario/--assembly/--problem", "no scene given",
                         "pass --scenario NAME (see `unbolt scenarios`), --assembly DIR or --problem FILE.cfg");
    LoadedScene out;
    if (scenario) {
        out.scene = assets::makeScenario(*scenario, clearanceOption(args)).scene;
        out.label = *scenario;
    } else {
        if (args.has("clearance"))
            throw InputError("--clearance", "applies to built-in scenarios only", "drop it, or use --scenario");
        LoadOptions options;
        options.decomposition.concavity = args.number("hacd-concavity", options.decomposition.concavity, 1e-9, 1.0);
        if (args.has("penetration-tolerance"))  // the decompositions are checked with the plan's tolerance
            options.penetrationTolerance = args.number("penetration-tolerance", 0.0, 1e-300, 1e300);
        options.showProgress = true;  // stage and triangle count on stderr once a load passes 2 s
        if (problem) {
            out.scene = loadProblemFile(*problem, options);
            out.label = out.scene->name;
        } else {
            out.scene = loadAssembly(*assembly, options);
            out.label = *assembly;
        }
    }
    return out;
}

ProblemOptions problemOptions(const Args& args, const Scene& scene) {
    ProblemOptions o;
    o.rotation = args.flag("rotation") || scene.rotationAllowed;
    o.adaptiveTolerance = args.flag("adaptive-tolerance");
    if (args.has("penetration-tolerance")) {
        if (o.adaptiveTolerance)
            throw InputError("--penetration-tolerance", "conflicts with --adaptive-tolerance", "pick one");
        o.penetrationTolerance = args.number("penetration-tolerance", 0.0, -1e300, 1e300);
    }
    if (args.has("goal-tolerance")) o.goalTolerance = args.number("goal-tolerance", 0.0, 0.0, 1e300);
    return o;
}

}  // namespace unbolt::cli
