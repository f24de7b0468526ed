// Fuzz target: an OMPL.app problem file (.cfg) text. Bad input must end in InputError; anything else is a finding.
#include <cstdint>
#include <string>

#include "core/Errors.h"
#include "core/OmplAppConfig.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const unbolt::OmplAppConfig cfg = unbolt::parseOmplAppConfig(text, "fuzz/problem.cfg");
        (void)cfg.start.rotation();
        (void)unbolt::mapOmplAppPlanner(cfg.planners.empty() ? std::string() : cfg.planners.front().name, {"rrt", "mabrrt"});
    } catch (const unbolt::InputError&) {
    }
    return 0;
}
