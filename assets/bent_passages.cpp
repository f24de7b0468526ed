// The bending scenarios: slide-lift, dog-leg, snap-fit, s-bore.
//
// Each is a guide block with a closed, axis-aligned channel and a moving part made of boxes (a head in
// the channel, a stem out through a slot). The channel is built from the reference path itself: the
// void is the union, over the path's straight segments, of each moving box grown by the clearance c and
// swept along the segment (a box again, since every segment is axis-aligned). The block is the outer box
// minus that void, cut exactly into boxes on the grid of all box faces. So the reference path keeps a
// gap of exactly c on every side that has a wall, and no straight translation leaves the channel.
#include <algorithm>
#include <array>

#include "assets/detail/Builtin.h"
#include "core/Errors.h"

namespace unbolt::assets::detail {

namespace {

struct Box {
    Vec3 lo, hi;
};

Box grown(const Box& b, double c) { return {b.lo - Vec3::Constant(c), b.hi + Vec3::Constant(c)}; }

/// The volume swept by box b translated from t0 to t1 along an axis-aligned segment.
Box swept(const Box& b, const Vec3& t0, const Vec3& t1) {
    const Vec3 d = t1 - t0;
    if ((d.array() != 0.0).count() > 1)
        throw InputError("bent-passage scenario", "reference path segment is not axis-aligned", "fix the generator");
    return {b.lo + t0.cwiseMin(t1), b.hi + t0.cwiseMax(t1)};
}

/// outer minus the union of `voids`, as boxes: cells of the grid of all box faces, merged greedily
/// along x, then y, then z.
std::vector<Polytope> boxMinus(const Box& outer, const std::vector<Box>& voids) {
    std::array<std::vector<double>, 3> grid;
    for (int a = 0; a < 3; ++a) {
        auto& g = grid[a];
        g = {outer.lo[a], outer.hi[a]};
        for (const Box& v : voids)
            for (double x : {v.lo[a], v.hi[a]})
                if (x > outer.lo[a] && x < outer.hi[a]) g.push_back(x);
        std::sort(g.begin(), g.end());
        g.erase(std::unique(g.begin(), g.end()), g.end());
    }
    const int nx = static_cast<int>(grid[0].size()) - 1, ny = static_cast<int>(grid[1].size()) - 1,
              nz = static_cast<int>(grid[2].size()) - 1;
    auto index = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
    std::vector<char> free(static_cast<std::size_t>(nx * ny * nz), 0);  // void or already taken
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Vec3 m(0.5 * (grid[0][i] + grid[0][i + 1]), 0.5 * (grid[1][j] + grid[1][j + 1]),
                             0.5 * (grid[2][k] + grid[2][k + 1]));
                for (const Box& v : voids)
                    if ((m.array() > v.lo.array()).all() && (m.array() < v.hi.array()).all()) free[index(i, j, k)] = 1;
            }
    auto solidRange = [&](int i0, int i1, int j0, int j1, int k0, int k1) {
        for (int k = k0; k <= k1; ++k)
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i)
                    if (free[index(i, j, k)]) return false;
        return true;
    };
    std::vector<Polytope> pieces;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                if (free[index(i, j, k)]) continue;
                int i1 = i, j1 = j, k1 = k;
                while (i1 + 1 < nx && solidRange(i1 + 1, i1 + 1, j, j, k, k)) ++i1;
                while (j1 + 1 < ny && solidRange(i, i1, j1 + 1, j1 + 1, k, k)) ++j1;
                while (k1 + 1 < nz && solidRange(i, i1, j, j1, k1 + 1, k1 + 1)) ++k1;
                for (int kk = k; kk <= k1; ++kk)
                    for (int jj = j; jj <= j1; ++jj)
                        for (int ii = i; ii <= i1; ++ii) free[index(ii, jj, kk)] = 1;
                pieces.push_back(Polytope::box(Vec3(grid[0][i], grid[1][j], grid[2][k]),
                                               Vec3(grid[0][i1 + 1], grid[1][j1 + 1], grid[2][k1 + 1])));
            }
    return pieces;
}

/// The scenario of a moving part (boxes, parts[0]) in a block `outer` whose channel follows `path`.
Scenario channelScenario(const std::string& name, const std::string& partName, double c, const std::vector<Box>& part,
                         const Box& outer, const std::vector<Vec3>& path, double passageLength) {
    std::vector<Box> voids;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        for (const Box& b : part) voids.push_back(swept(grown(b, c), path[i], path[i + 1]));
    PartBuilder moving(partName);
    for (const Box& b : part) moving.add(Polytope::box(b.lo, b.hi));
    PartBuilder block("guide-block");
    block.add(boxMinus(outer, voids));
    Scenario s;
    s.scene = makeScene(name, {moving.build(), block.build()}, c);
    s.referencePath = path;
    s.passageLength = passageLength;
    return s;
}

}  // namespace

Scenario makeSlideLift(double c) {
    // Head 10 x 10 x 6 in a closed channel under an 8 mm lip, stem 4 x 4 up through a slot in the lip.
    // Slide 30 mm along x to the shaft, lift 15 mm out through the top (z = 14).
    const std::vector<Box> part = {{Vec3(-5, -5, 0), Vec3(5, 5, 6)}, {Vec3(-2, -2, 6), Vec3(2, 2, 26)}};
    const Box outer{Vec3(-15, -15, -8), Vec3(45, 15, 14)};
    return channelScenario("slide-lift", "slider", c, part, outer, {Vec3::Zero(), Vec3(30, 0, 0), Vec3(30, 0, 15)},
                           30.0 + 14.0);
}

Scenario makeDogLeg(double c) {
    // Head 10 x 8 x 8, stem 4 x 4 out of the front face (+y) through a slot: 50 along x, jog 16 up,
    // out along x through the end face (x = 70).
    const std::vector<Box> part = {{Vec3(-5, -4, -4), Vec3(5, 4, 4)}, {Vec3(-2, 4, -2), Vec3(2, 16, 2)}};
    const Box outer{Vec3(-15, -12, -12), Vec3(70, 10, 28)};
    return channelScenario("dog-leg", "stud", c, part, outer,
                           {Vec3::Zero(), Vec3(50, 0, 0), Vec3(50, 0, 16), Vec3(76, 0, 16)}, 50.0 + 16.0 + 25.0);
}

Scenario makeSnapFit(double c) {
    // Latch: head 12 x 10 x 6 held under a catch (only a 4 x 4 stem passes up through it). Pressed 3 mm
    // in (the head's top clears the catch's underside), it slides 30 mm along x, then lifts out (top z = 14).
    const std::vector<Box> part = {{Vec3(-6, -5, 0), Vec3(6, 5, 6)}, {Vec3(-2, -2, 6), Vec3(2, 2, 24)}};
    const Box outer{Vec3(-16, -14, -10), Vec3(45, 14, 14)};
    return channelScenario("snap-fit", "latch", c, part, outer,
                           {Vec3::Zero(), Vec3(0, 0, -3), Vec3(30, 0, -3), Vec3(30, 0, 15)}, 3.0 + 30.0 + 17.0);
}

Scenario makeSBore(double c) {
    // A 10 x 8 x 6 shoe (stem 4 x 4 out through the front face) along an S-shaped guide of five straight
    // legs: 40 along +x, 14 up, 40 back along -x, 14 up, then 61 along +x out through the end face.
    const std::vector<Box> part = {{Vec3(-5, -4, -3), Vec3(5, 4, 3)}, {Vec3(-2, 4, -2), Vec3(2, 18, 2)}};
    const Box outer{Vec3(-15, -12, -12), Vec3(55, 10, 40)};
    return channelScenario("s-bore", "shoe", c, part, outer,
                           {Vec3::Zero(), Vec3(40, 0, 0), Vec3(40, 0, 14), Vec3(0, 0, 14), Vec3(0, 0, 28), Vec3(61, 0, 28)},
                           40.0 + 14.0 + 40.0 + 14.0 + 60.0);
}

}  // namespace unbolt::assets::detail
