// The final re-validation of a saved path, each walk timed on its own: checkPath (convex pieces) and
// checkPathOnTriangles (the original triangles), with the poses each probed.
//   bench_revalid --scenario nut-bolt --path out/nut/path.csv
//   bench_revalid --assembly /tmp/ub-m --path out/ub/path.csv [--rotation] [--repeat 3]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "assets/Scenarios.h"
#include "core/AssemblyFolder.h"
#include "core/Errors.h"
#include "core/PathCheck.h"
#include "core/Problem.h"
#include "sim/PathFile.h"

using namespace unbolt;

namespace {

void usage() {
    std::printf("usage: bench_revalid (--scenario NAME | --assembly DIR) --path CSV [--rotation] [--repeat N]\n"
                "Times checkPath (pieces) and checkPathOnTriangles on a saved path (path.csv of `unbolt plan`).\n");
}

template <typename F>
double seconds(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    std::string scenario, assembly, pathFile;
    bool rotation = false;
    int repeat = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            usage();
            return 0;
        } else if (a == "--scenario") {
            scenario = value();
        } else if (a == "--assembly") {
            assembly = value();
        } else if (a == "--path") {
            pathFile = value();
        } else if (a == "--rotation") {
            rotation = true;
        } else if (a == "--repeat") {
            repeat = std::max(1, std::atoi(value().c_str()));
        } else {
            std::fprintf(stderr, "unknown option %s (see --help)\n", a.c_str());
            return 2;
        }
    }
    if (scenario.empty() == assembly.empty() || pathFile.empty()) {
        usage();
        return 2;
    }
    try {
        const auto scene = assembly.empty() ? assets::makeScenario(scenario).scene : loadAssembly(assembly);
        ProblemOptions options;
        options.rotation = rotation || scene->rotationAllowed;
        const ExtractionProblem problem = makeProblem(scene, options);
        const std::vector<Pose> path = sim::readPathCsv(pathFile, problem);
        std::printf("%s: %zu poses, tolerance %g, scale %g\n", assembly.empty() ? scenario.c_str() : assembly.c_str(),
                    path.size(), problem.tolerance, problem.scale);
        for (int r = 0; r < repeat; ++r) {
            PathCheckResult pieces, triangles;
            const double sp = seconds([&] { pieces = checkPath(problem, path); });
            const double st = seconds([&] { triangles = checkPathOnTriangles(problem, path); });
            std::printf("pieces    %8.3f s  %6zu poses  %s  max depth %.3g\n", sp, pieces.posesChecked,
                        pieces.valid ? "valid" : "INVALID", pieces.maxDepth);
            std::printf("triangles %8.3f s  %6zu poses  %s  max depth %.3g\n", st, triangles.posesChecked,
                        triangles.valid ? "valid" : "INVALID", triangles.maxDepth);
        }
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    return 0;
}
