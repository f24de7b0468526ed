// The scaling families of the multi-part assemblies: bolted stacks and interlocking towers of N parts.
#include "assets/Assemblies.h"
#include "assets/detail/AssemblyParts.h"

namespace unbolt::assets {

using namespace detail;

MultiPartScenario boltedStack(int parts, double c) {
    MultiPartScenario s = emptyScenario("stack-" + std::to_string(parts), c, {"plate-0"});
    const double half = 20.0, layer = 4.0, hole = 3.0, head = 5.0, d = 10.0;
    auto pos = [&](int j) { return Vec2(j % 2 ? d : -d, 0.0); };
    // Parts in order: plate-0 (base), plate-1, bolt-1, plate-2, bolt-2, ...; plate j spans z 8j..8j+8.
    const int plates = parts / 2 + 1;        // plate-0 .. plate-(plates-1)
    const int bolts = (parts - 1) / 2;       // bolt-1 .. bolt-bolts
    const Rect outer = square(Vec2::Zero(), half);
    for (int j = 0; j < plates; ++j) {
        const double z = 2 * layer * j;
        std::vector<Rect> low, high;
        if (j >= 1 && j <= bolts) low.push_back(square(pos(j), hole));          // its bolt's shank
        if (j >= 2 && j - 1 <= bolts) low.push_back(square(pos(j - 1), head + c));  // the head of the bolt below
        if (j >= 1 && j <= bolts) high.push_back(square(pos(j), hole));
        if (j + 1 <= bolts) high.push_back(square(pos(j + 1), hole));  // the tip of the bolt above
        std::vector<Polytope> pieces = gridPlate(outer, low, z, z + layer);
        for (const Polytope& p : gridPlate(outer, high, z + layer, z + 2 * layer)) pieces.push_back(p);
        addPart(s, "plate-" + std::to_string(j), pieces);
        if (j >= 1 && j <= bolts)
            addPart(s, "bolt-" + std::to_string(j),
                    squareBolt(pos(j), hole - c, head, z - layer + 1, z + 2 * layer, z + 2 * layer + 3));
    }
    const double out = 2 * layer * plates + 10;
    for (int j = plates - 1; j >= 1; --j) {
        if (j <= bolts) pull(s, "bolt-" + std::to_string(j), Vec3::UnitZ(), out);
        pull(s, "plate-" + std::to_string(j), Vec3::UnitZ(), out);
    }
    return s;
}

MultiPartScenario interlockingTower(int parts, double c) {
    MultiPartScenario s = emptyScenario("tower-" + std::to_string(parts), c, {"block-0"});
    const double half = 15.0, height = 10.0, pocket = 3.0, tab = 2.5, tabHalf = 4.0;
    auto pos = [&](int j) { return Vec2(j % 2 ? 8.0 : -8.0, j % 3 ? 4.0 : -4.0); };
    const Rect outer = square(Vec2::Zero(), half);
    for (int j = 0; j < parts; ++j) {
        const double z = height * j;
        std::vector<Rect> holes;
        if (j >= 1) holes.push_back(square(pos(j), tabHalf + c));  // the tab of the block below
        std::vector<Polytope> pieces = gridPlate(outer, holes, z, z + pocket);
        pieces.push_back(block(Vec3(-half, -half, z + pocket), Vec3(half, half, z + height)));
        if (j + 1 < parts)
            pieces.push_back(block(Vec3(pos(j + 1).x() - tabHalf, pos(j + 1).y() - tabHalf, z + height),
                                   Vec3(pos(j + 1).x() + tabHalf, pos(j + 1).y() + tabHalf, z + height + tab)));
        addPart(s, "block-" + std::to_string(j), pieces);
    }
    for (int j = parts - 1; j >= 1; --j) pull(s, "block-" + std::to_string(j), Vec3::UnitZ(), height * parts + 10);
    return s;
}

}  // namespace unbolt::assets
