// The six-piece burr of the built-in multi-part assemblies.
#include "assets/Assemblies.h"
#include "assets/detail/AssemblyParts.h"

#include <set>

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

/// A piece's cubes as few boxes (greedy: each box grown from its lowest free cube along x, then y, then z).
std::vector<std::array<std::array<int, 3>, 2>> mergedBoxes(const std::set<std::array<int, 3>>& cubes) {
    std::set<std::array<int, 3>> free = cubes;
    std::vector<std::array<std::array<int, 3>, 2>> boxes;
    auto all = [&](std::array<int, 3> lo, std::array<int, 3> hi) {  // every cube of [lo, hi) free
        for (int x = lo[0]; x < hi[0]; ++x)
            for (int y = lo[1]; y < hi[1]; ++y)
                for (int z = lo[2]; z < hi[2]; ++z)
                    if (!free.count({x, y, z})) return false;
        return true;
    };
    while (!free.empty()) {
        const std::array<int, 3> lo = *free.begin();
        std::array<int, 3> hi = {lo[0] + 1, lo[1] + 1, lo[2] + 1};
        for (int axis = 0; axis < 3; ++axis)
            for (;;) {
                std::array<int, 3> a = lo, b = hi;
                a[axis] = hi[axis];
                b[axis] = hi[axis] + 1;
                if (!all(a, b)) break;
                ++hi[axis];
            }
        for (int x = lo[0]; x < hi[0]; ++x)
            for (int y = lo[1]; y < hi[1]; ++y)
                for (int z = lo[2]; z < hi[2]; ++z) free.erase({x, y, z});
        boxes.push_back({lo, hi});
    }
    return boxes;
}

}  // namespace

MultiPartScenario burr(double c) {
    MultiPartScenario s = emptyScenario("burr", c, {});
    for (std::size_t p = 0; p < kCubes.size(); ++p) {
        const std::set<std::array<int, 3>> cubes(kCubes[p].begin(), kCubes[p].end());
        // Each box shrunk by c / 2 on the faces that do not lie on more of its own piece: a clearance c between
        // any two pieces, none inside a piece.
        std::vector<Polytope> pieces;
        for (const auto& [lo, hi] : mergedBoxes(cubes)) {
            Vec3 a = kCube * Vec3(lo[0], lo[1], lo[2]), b = kCube * Vec3(hi[0], hi[1], hi[2]);
            for (int axis = 0; axis < 3; ++axis)
                for (int side = 0; side < 2; ++side) {
                    const int layer = side ? hi[axis] : lo[axis] - 1;
                    bool own = true;
                    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                    for (int i = lo[u]; i < hi[u] && own; ++i)
                        for (int j = lo[v]; j < hi[v] && own; ++j) {
                            std::array<int, 3> q{};
                            q[axis] = layer;
                            q[u] = i;
                            q[v] = j;
                            own = cubes.count(q) > 0;
                        }
                    if (own) continue;
                    if (side) b[axis] -= c / 2;
                    else a[axis] += c / 2;
                }
            pieces.push_back(block(a, b));
        }
        addPart(s, kNames[p], pieces);
    }
    for (const auto& [p, d] : kPulls) pull(s, kNames[p], Vec3(d[0], d[1], d[2]), 10 * kCube + 2);
    return s;
}

}  // namespace unbolt::assets
