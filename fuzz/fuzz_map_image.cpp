// Fuzz target: a 2-D map image (PGM P2/P5 or PNG) decoded into an occupancy map, then queried at its
// corners and centre. Bad input must end in InputError; anything else is a finding.
#include <cstdint>
#include <string>

#include "assets/Environments2D.h"
#include "core/Errors.h"

using unbolt::assets::Vec2;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        const auto map = unbolt::assets::OccupancyMap::decode(bytes, "fuzz/map", 0.5);
        const double w = 0.5 * map.width(), h = 0.5 * map.height();
        for (const Vec2& p : {Vec2(0, 0), Vec2(w - 1e-9, h - 1e-9), Vec2(w / 2, h / 2),
                                      Vec2(w, h), Vec2(-1, -1)})
            (void)map.isFree(p);
    } catch (const unbolt::InputError&) {
    }
    return 0;
}
