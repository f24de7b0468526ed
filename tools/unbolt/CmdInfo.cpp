#include <cstdio>

#include "core/Problem.h"
#include "tools/unbolt/Commands.h"
#include "tools/unbolt/SceneSource.h"

namespace unbolt::cli {

int runInfo(const std::vector<std::string>& argv) {
    Args args(argv, kSceneOptions, kSceneFlags);
    if (args.help()) {
        std::printf(
            "usage: unbolt info (--scenario NAME | --assembly DIR) [options]\n\n"
            "Loads the assembly, checks the start (assembled) state and prints the scene summary.\n"
            "Exit code 0 when the start is valid, 1 when it penetrates or is already separated.\n\n%s",
            kSceneHelp);
        return 0;
    }
    const LoadedScene loaded = loadScene(args);
    const ExtractionProblem problem = makeProblem(loaded.scene, problemOptions(args, *loaded.scene));
    std::printf("%s", describe(problem).c_str());
    if (problem.startStatus == StartStatus::Penetrating)
        std::printf("start penetrates %.6g deep (tolerance %.6g): pass --penetration-tolerance or "
                    "--adaptive-tolerance to proceed knowingly\n",
                    problem.startDepth, problem.tolerance);
    return problem.startStatus == StartStatus::Valid ? 0 : 1;
}

}  // namespace unbolt::cli
