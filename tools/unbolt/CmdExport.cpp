#include <cstdio>

#include "core/AssemblyFolder.h"
#include "core/Errors.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/SceneSource.h"

namespace unbolt::cli {

int runExport(const std::vector<std::string>& argv) {
    std::set<std::string> valued = kSceneOptions;
    valued.insert("out");
    Args args(argv, valued, kSceneFlags);
    if (args.help()) {
        std::printf(
            "usage: unbolt export (--scenario NAME | --assembly DIR) --out DIR\n\n"
            "Writes the assembly in the Assemble-Them-All layout: 0.obj (moving), 1.obj (fixed), each\n"
            "convex piece its own OBJ object, and scenario.json. Loading DIR back plans the same.\n\n%s"
            "  --out DIR                    output folder (created)\n",
            kSceneHelp);
        return 0;
    }
    const auto out = args.get("out");
    if (!out) throw InputError("--out", "missing", "name the folder to write");
    const LoadedScene loaded = loadScene(args);
    exportAssembly(*loaded.scene, *out);
    std::printf("wrote %s: %zu parts, %zu convex pieces\n", out->c_str(), loaded.scene->parts.size(),
                loaded.scene->pieceCount());
    return 0;
}

}  // namespace unbolt::cli
