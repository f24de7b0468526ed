#include <cstdio>

#include "core/AssemblyFolder.h"
#include "core/Errors.h"
#include "core/MeshSoup.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/SceneSource.h"

namespace unbolt::cli {

int runExport(const std::vector<std::string>& argv) {
    std::set<std::string> valued = kSceneOptions;
    valued.insert("out");
    std::set<std::string> flags = kSceneFlags;
    flags.insert("soup");
    Args args(argv, valued, flags);
    if (args.help()) {
        std::printf(
            "usage: unbolt export (--scenario NAME | --assembly DIR) --out DIR [--soup]\n\n"
            "Writes the assembly in the Assemble-Them-All layout: 0.obj (moving), 1.obj (fixed), each\n"
            "convex piece its own OBJ object, and scenario.json. Loading DIR back plans the same.\n\n%s"
            "  --out DIR                    output folder (created)\n"
            "  --soup                       write the meshes as users bring them instead: 0.stl, 1.stl, ... one\n"
            "                               unwelded float32 STL per part, double-sided faces, no faces inside a\n"
            "                               part (open shells where its pieces met); the loader repairs them\n",
            kSceneHelp);
        return 0;
    }
    const auto out = args.get("out");
    if (!out) throw InputError("--out", "missing", "name the folder to write");
    const LoadedScene loaded = loadScene(args);
    if (args.flag("soup"))
        exportSoup(*loaded.scene, *out);
    else
        exportAssembly(*loaded.scene, *out);
    std::printf("wrote %s: %zu parts, %zu convex pieces\n", out->c_str(), loaded.scene->parts.size(),
                loaded.scene->pieceCount());
    return 0;
}

}  // namespace unbolt::cli
