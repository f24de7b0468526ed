#include <chrono>
#include <cstdio>

#include "core/Problem.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/OmplAppCli.h"
#include "tools/unbolt/SceneSource.h"

namespace unbolt::cli {

int runInfo(const std::vector<std::string>& argv) {
    Args args(argv, kSceneOptions, kSceneFlags);
    if (args.help()) {
        std::printf(
            "usage: unbolt info (--scenario NAME | --assembly DIR | --problem FILE.cfg) [options]\n\n"
            "Loads the assembly, checks the start (assembled) state and prints the scene summary; for meshes\n"
            "read from files, each part's repair and then its collision pieces, and each load stage's time.\n"
            "Exit code 0 when the start is valid, 1 when it penetrates or is already separated.\n\n%s",
            kSceneHelp);
        return 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const LoadedScene loaded = loadScene(args);
    const auto t1 = std::chrono::steady_clock::now();
    const ExtractionProblem problem = makeProblem(loaded.scene, problemOptions(args, *loaded.scene));
    const auto t2 = std::chrono::steady_clock::now();
    std::printf("%s%s", describe(problem).c_str(), describeOmplApp(*loaded.scene).c_str());
    // Where the load went: every stage of the assembly loader, then the collision structures of the problem.
    auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    for (const auto& stage : loaded.scene->loadStages)
        std::printf("load stage   %s: %.3f s (%zu triangles)\n", stage.name.c_str(), stage.seconds, stage.triangles);
    std::printf("load stage   collision structures: %.3f s\n", seconds(t1, t2));
    std::printf("load time    %.3f s\n", seconds(t0, t2));
    if (problem.startStatus == StartStatus::Penetrating)
        std::printf("start penetrates %.6g deep (tolerance %.6g): pass --penetration-tolerance or "
                    "--adaptive-tolerance to proceed knowingly\n",
                    problem.startDepth, problem.tolerance);
    return problem.startStatus == StartStatus::Valid ? 0 : 1;
}

}  // namespace unbolt::cli
