// The six-piece burr of the built-in multi-part assemblies.
#include "assets/Assemblies.h"
#include "assets/detail/AssemblyParts.h"

namespace unbolt::assets {

using namespace detail;

namespace {

/// The pieces' unit cubes (cube (i, j, k) spans [i, i+1] x [j, j+1] x [k, k+1] in units of kCube): three pairs
/// of 2 x 2 x 8 sticks along x, y and z crossing in a 4 x 4 x 4 core, the contested core cubes shared out so
/// that the key (the first, unnotched) is the only piece that can move at all, and after it every piece leaves
/// by a straight pull (found by a search over the shares; kPulls are those pulls).
const std::vector<std::vector<std::array<int, 3>>> kCubes = {
    {{-4, -1, 0}, {-4, -1, 1}, {-4, 0, 0}, {-4, 0, 1}, {-3, -1, 0}, {-3, -1, 1}, {-3, 0, 0}, {-3, 0, 1}, {-2, -1, 0}, {-2, -1, 1}, {-2, 0, 0}, {-2, 0, 1}, {-1, -1, 0}, {-1, -1, 1}, {-1, 0, 0}, {-1, 0, 1}, {0, -1, 0}, {0, -1, 1}, {0, 0, 0}, {0, 0, 1}, {1, -1, 0}, {1, -1, 1}, {1, 0, 0}, {1, 0, 1}, {2, -1, 0}, {2, -1, 1}, {2, 0, 0}, {2, 0, 1}, {3, -1, 0}, {3, -1, 1}, {3, 0, 0}, {3, 0, 1}},
    {{-4, -1, -2}, {-4, -1, -1}, {-4, 0, -2}, {-4, 0, -1}, {-3, -1, -2}, {-3, -1, -1}, {-3, 0, -2}, {-3, 0, -1}, {-2, -1, -2}, {-2, 0, -2}, {-1, -1, -2}, {-1, 0, -2}, {0, 0, -2}, {1, -1, -2}, {1, 0, -2}, {2, -1, -2}, {2, -1, -1}, {2, 0, -2}, {2, 0, -1}, {3, -1, -2}, {3, -1, -1}, {3, 0, -2}, {3, 0, -1}},
    {{0, -4, -1}, {0, -4, 0}, {0, -3, -1}, {0, -3, 0}, {0, -2, 0}, {0, 0, -1}, {0, 1, -1}, {0, 2, -1}, {0, 2, 0}, {0, 3, -1}, {0, 3, 0}, {1, -4, -1}, {1, -4, 0}, {1, -3, -1}, {1, -3, 0}, {1, -2, -1}, {1, -2, 0}, {1, -1, -1}, {1, 0, -1}, {1, 1, -1}, {1, 1, 0}, {1, 2, -1}, {1, 2, 0}, {1, 3, -1}, {1, 3, 0}},
    {{-2, -4, -1}, {-2, -4, 0}, {-2, -3, -1}, {-2, -3, 0}, {-2, -2, -1}, {-2, -2, 0}, {-2, -1, -1}, {-2, 0, -1}, {-2, 1, -1}, {-2, 1, 0}, {-2, 2, -1}, {-2, 2, 0}, {-2, 3, -1}, {-2, 3, 0}, {-1, -4, -1}, {-1, -4, 0}, {-1, -3, -1}, {-1, -3, 0}, {-1, 2, -1}, {-1, 2, 0}, {-1, 3, -1}, {-1, 3, 0}},
    {{-1, 0, -4}, {-1, 0, -3}, {-1, 0, 2}, {-1, 0, 3}, {-1, 1, -4}, {-1, 1, -3}, {-1, 1, -2}, {-1, 1, -1}, {-1, 1, 0}, {-1, 1, 1}, {-1, 1, 2}, {-1, 1, 3}, {0, 0, -4}, {0, 0, -3}, {0, 0, 2}, {0, 0, 3}, {0, 1, -4}, {0, 1, -3}, {0, 1, -2}, {0, 1, 0}, {0, 1, 1}, {0, 1, 2}, {0, 1, 3}},
    {{-1, -2, -4}, {-1, -2, -3}, {-1, -2, -2}, {-1, -2, -1}, {-1, -2, 0}, {-1, -2, 1}, {-1, -2, 2}, {-1, -2, 3}, {-1, -1, -4}, {-1, -1, -3}, {-1, -1, -1}, {-1, -1, 2}, {-1, -1, 3}, {0, -2, -4}, {0, -2, -3}, {0, -2, -2}, {0, -2, -1}, {0, -2, 1}, {0, -2, 2}, {0, -2, 3}, {0, -1, -4}, {0, -1, -3}, {0, -1, -1}, {0, -1, 2}, {0, -1, 3}},
};
const char* kNames[6] = {"key", "x-low", "y-high", "y-low", "z-high", "z-low"};
constexpr double kCube = 10.0;  // mm
/// The reference order (the last piece stays: nothing is left to pull it from) and each piece's pull.
const std::vector<std::pair<int, std::array<int, 3>>> kPulls = {
    {0, {1, 0, 0}}, {3, {0, 0, 1}}, {4, {-1, 0, 0}}, {1, {0, 1, 0}}, {2, {1, 0, 0}}};

}  // namespace

MultiPartScenario burr(double c) {
    MultiPartScenario s = emptyScenario("burr", c, {});
    for (std::size_t p = 0; p < kCubes.size(); ++p) {
        // Each cube shrunk by c / 2 on every side: a clearance c between any two pieces.
        std::vector<Polytope> pieces;
        for (const auto& v : kCubes[p]) {
            const Vec3 lo(v[0], v[1], v[2]);
            pieces.push_back(block(kCube * lo + Vec3::Constant(c / 2), kCube * (lo + Vec3::Ones()) - Vec3::Constant(c / 2)));
        }
        addPart(s, kNames[p], pieces);
    }
    for (const auto& [p, d] : kPulls) pull(s, kNames[p], Vec3(d[0], d[1], d[2]), 10 * kCube + 2);
    return s;
}

}  // namespace unbolt::assets
