#include <cstdio>

#include "core/AssemblyFolder.h"
#include "core/Errors.h"
#include "core/MeshSoup.h"
#include "core/OmplAppProblem.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/SceneSource.h"

namespace unbolt::cli {

int runExport(const std::vector<std::string>& argv) {
    std::set<std::string> valued = kSceneOptions;
    valued.insert({"out", "omplapp", "time-limit", "runs"});
    std::set<std::string> flags = kSceneFlags;
    flags.insert("soup");
    Args args(argv, valued, flags);
    if (args.help()) {
        std::printf(
            "usage: unbolt export (--scenario NAME | --assembly DIR | --problem FILE.cfg) (--out DIR [--soup] | --omplapp DIR)\n\n"
            "Writes the assembly in the Assemble-Them-All layout: 0.obj (moving), 1.obj (fixed), each\n"
            "convex piece its own OBJ object, and scenario.json. Loading DIR back plans the same.\n"
            "With --omplapp: OMPL.app's problem instead, NAME.cfg with NAME_robot.dae and NAME_env.dae (Collada,\n"
            "each convex piece its own node); goal.* is the end of a built-in's reference path (or the goal pose),\n"
            "the [unbolt] section keeps the \"disassembled\" goal, R^3/SE(3) and the tolerance, so --problem on it\n"
            "plans the same.\n\n%s"
            "  --out DIR                    output folder (created)\n"
            "  --soup                       write the meshes as users bring them instead: 0.stl, 1.stl, ... one\n"
            "                               unwelded float32 STL per part, double-sided faces, no faces inside a\n"
            "                               part (open shells where its pieces met); the loader repairs them\n"
            "  --omplapp DIR                write OMPL.app's .cfg + Collada meshes into DIR (created)\n"
            "  --time-limit S, --runs N     [benchmark] time_limit and run_count of the .cfg (default 10, 10)\n",
            kSceneHelp);
        return 0;
    }
    const auto out = args.get("out");
    const auto omplapp = args.get("omplapp");
    if (!out && !omplapp) throw InputError("--out", "missing", "name the folder to write (--out DIR or --omplapp DIR)");
    const LoadedScene loaded = loadScene(args);
    if (omplapp) {
        const std::optional<Pose> goal =
            args.has("scenario") ? std::optional<Pose>(referencePoses(args).back()) : std::nullopt;
        const auto cfg = exportOmplApp(*loaded.scene, goal, *omplapp, args.number("time-limit", 10.0, 1e-3, 1e7),
                                       args.integer("runs", 10, 1, 1000000000L));
        std::printf("wrote %s and its robot and world meshes (Collada)\n", cfg.string().c_str());
        if (!out) return 0;
    }
    if (args.flag("soup"))
        exportSoup(*loaded.scene, *out);
    else
        exportAssembly(*loaded.scene, *out);
    std::printf("wrote %s: %zu parts, %zu convex pieces\n", out->c_str(), loaded.scene->parts.size(),
                loaded.scene->pieceCount());
    return 0;
}

}  // namespace unbolt::cli
