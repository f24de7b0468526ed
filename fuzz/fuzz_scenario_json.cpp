// Fuzz target: scenario.json text into a scene. Bad input must end in InputError; anything else is a finding.
#include <cstdint>
#include <string>

#include "core/AssemblyFolder.h"
#include "core/Errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    unbolt::Scene scene;
    try {
        unbolt::applyScenarioJson(text, "fuzz/scenario.json", scene);
    } catch (const unbolt::InputError&) {
    }
    return 0;
}
