// Fuzz target: a path file as `unbolt replay` reads it, against the socket scenario in R^3 or SE(3)
// (the first byte chooses: odd = SE(3)). Bad input must end in InputError; anything else is a finding.
#include <cstdint>
#include <memory>
#include <string>

#include "assets/Scenarios.h"
#include "core/Errors.h"
#include "core/Problem.h"
#include "sim/PathFile.h"

namespace {
const unbolt::ExtractionProblem& problem(bool rotation) {
    static const auto scene = unbolt::assets::makeScenario("socket").scene;
    static const unbolt::ExtractionProblem translation = unbolt::makeProblem(scene, {});
    static const unbolt::ExtractionProblem se3 = [] {
        unbolt::ProblemOptions options;
        options.rotation = true;
        return unbolt::makeProblem(scene, options);
    }();
    return rotation ? se3 : translation;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    problem(false);
    problem(true);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const bool rotation = data[0] & 1;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    try {
        const auto path = unbolt::sim::parsePathCsv(text, "fuzz/path.csv", problem(rotation));
        // What replay does first with it: the text the tools write back must parse to the same poses.
        const auto again = unbolt::sim::parsePathCsv(unbolt::sim::formatPathCsv(path, rotation), "fuzz/round-trip",
                                                     problem(rotation));
        if (again.size() != path.size()) __builtin_trap();
    } catch (const unbolt::InputError&) {
    }
    return 0;
}
