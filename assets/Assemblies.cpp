#include "assets/Assemblies.h"

#include <algorithm>
#include <set>

#include "assets/detail/AssemblyParts.h"
#include "core/Errors.h"

namespace unbolt::assets {

namespace detail {

Rect square(const Vec2& center, double half) { return {center - Vec2(half, half), center + Vec2(half, half)}; }

Polytope block(const Vec3& min, const Vec3& max) { return Polytope::box(min, max); }

std::vector<Polytope> gridPlate(const Rect& outer, const std::vector<Rect>& holes, double z0, double z1) {
    std::set<double> xs = {outer.min.x(), outer.max.x()}, ys = {outer.min.y(), outer.max.y()};
    for (const Rect& h : holes) {
        xs.insert({h.min.x(), h.max.x()});
        ys.insert({h.min.y(), h.max.y()});
    }
    const std::vector<double> x(xs.begin(), xs.end()), y(ys.begin(), ys.end());
    std::vector<Polytope> pieces;
    for (std::size_t j = 0; j + 1 < y.size(); ++j) {
        // Runs of solid cells along x become one box.
        std::size_t i = 0;
        while (i + 1 < x.size()) {
            auto solid = [&](std::size_t k) {
                const Vec2 c(0.5 * (x[k] + x[k + 1]), 0.5 * (y[j] + y[j + 1]));
                if ((c.array() < outer.min.array()).any() || (c.array() > outer.max.array()).any()) return false;
                return std::none_of(holes.begin(), holes.end(), [&](const Rect& h) {
                    return (c.array() > h.min.array()).all() && (c.array() < h.max.array()).all();
                });
            };
            if (!solid(i)) {
                ++i;
                continue;
            }
            std::size_t end = i;
            while (end + 1 < x.size() - 1 && solid(end + 1)) ++end;
            pieces.push_back(Polytope::box(Vec3(x[i], y[j], z0), Vec3(x[end + 1], y[j + 1], z1)));
            i = end + 1;
        }
    }
    return pieces;
}

std::vector<Polytope> squareBolt(const Vec2& at, double shank, double head, double z0, double z1, double z2) {
    return {Polytope::box(Vec3(at.x() - shank, at.y() - shank, z0), Vec3(at.x() + shank, at.y() + shank, z1)),
            Polytope::box(Vec3(at.x() - head, at.y() - head, z1), Vec3(at.x() + head, at.y() + head, z2))};
}

std::vector<Polytope> squareRing(const Vec2& at, double outer, double inner, double z0, double z1) {
    return gridPlate(square(at, outer), {square(at, inner)}, z0, z1);
}

void addPart(MultiPartScenario& s, const std::string& name, const std::vector<Polytope>& pieces) {
    PartBuilder b(name);
    b.add(pieces);
    s.scene->parts.push_back(b.build());
}

void pull(MultiPartScenario& s, const std::string& part, const Vec3& dir, double length) {
    Pose end;
    end.translation = length * dir.normalized();
    s.reference.push_back({part, {Pose{}, end}});
}

MultiPartScenario emptyScenario(const std::string& name, double clearance, const std::vector<std::string>& fixed) {
    MultiPartScenario s;
    s.scene = std::make_shared<Scene>();
    s.scene->name = name;
    s.scene->units = "mm";
    s.scene->penetrationTolerance = clearance / 10;
    s.scene->fixedParts = fixed;
    s.clearance = clearance;
    return s;
}

}  // namespace detail

using namespace detail;

MultiPartScenario nestedBoxes(int levels, double c) {
    MultiPartScenario s = emptyScenario("nested-boxes", c, {"box-0"});
    const double w = 2.0;  // wall, floor and lid thickness
    double half = 30.0, floor = 0.0, top = 40.0;
    for (int k = 0; k < levels; ++k) {
        const std::string n = std::to_string(k);
        const double in = half - w;
        addPart(s, "box-" + n,
                {block(Vec3(-half, -half, floor), Vec3(half, half, floor + w)),
                 block(Vec3(-half, -half, floor + w), Vec3(-in, half, top)),
                 block(Vec3(in, -half, floor + w), Vec3(half, half, top)),
                 block(Vec3(-in, -half, floor + w), Vec3(in, -in, top)),
                 block(Vec3(-in, in, floor + w), Vec3(in, half, top))});
        addPart(s, "lid-" + n, {block(Vec3(-half, -half, top), Vec3(half, half, top + w))});
        // The next box stands on this floor, its lid a clearance below this lid.
        half = in - c;
        floor += w;
        top -= w + c;
    }
    const double out = 40.0 + 4 * w;  // past the outer box's top
    for (int k = 0; k < levels; ++k) pull(s, "lid-" + std::to_string(k), Vec3::UnitZ(), out);
    for (int k = levels - 1; k >= 1; --k) pull(s, "box-" + std::to_string(k), Vec3::UnitZ(), out);
    return s;
}

MultiPartScenario boltedFlange(double c) {
    MultiPartScenario s = emptyScenario("flange", c, {"base"});
    const double hole = 3.0, pitch = 20.0;
    std::vector<Vec2> at;
    for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
            if (i || j) at.push_back(Vec2(i * pitch, j * pitch));
    std::vector<Rect> holes;
    for (const Vec2& p : at) holes.push_back(square(p, hole));
    addPart(s, "base", gridPlate(square(Vec2::Zero(), 32), holes, 0, 8));
    addPart(s, "gasket", gridPlate(square(Vec2::Zero(), 30), holes, 8, 9.5));
    // The flange's rim reaches down to the base around the gasket: the gasket cannot slide out sideways.
    std::vector<Polytope> flange = gridPlate(square(Vec2::Zero(), 32), holes, 9.5, 17.5);
    for (const Polytope& p : squareRing(Vec2::Zero(), 32, 30 + c, 8, 9.5)) flange.push_back(p);
    addPart(s, "flange", flange);
    for (std::size_t b = 0; b < at.size(); ++b) {
        const std::string name = "bolt-" + std::to_string(b + 1);
        addPart(s, name, squareBolt(at[b], hole - c, 5.0, 1.0, 17.5, 20.5));
        pull(s, name, Vec3::UnitZ(), 25);
    }
    pull(s, "flange", Vec3::UnitZ(), 25);
    pull(s, "gasket", Vec3::UnitZ(), 25);
    return s;
}

MultiPartScenario gearbox(double c) {
    MultiPartScenario s = emptyScenario("gearbox", c, {"housing"});
    const double top = 40.0, lid = 4.0;
    const Vec2 shafts[2] = {Vec2(-12, 0), Vec2(12, 0)};
    std::vector<Vec2> bolts;
    for (double x : {-25.0, 25.0})
        for (double y : {-15.0, 15.0}) bolts.push_back(Vec2(x, y));
    // Housing: floor, four walls, a hollow post under each bolt.
    std::vector<Polytope> housing = {block(Vec3(-34, -24, 0), Vec3(34, 24, 4)),
                                     block(Vec3(-34, -24, 4), Vec3(-30, 24, top)),
                                     block(Vec3(30, -24, 4), Vec3(34, 24, top)),
                                     block(Vec3(-30, -24, 4), Vec3(30, -20, top)),
                                     block(Vec3(-30, 20, 4), Vec3(30, 24, top))};
    for (const Vec2& b : bolts)
        for (const Polytope& p : squareRing(b, 4.0, 2.0, 4, top)) housing.push_back(p);
    addPart(s, "housing", housing);
    std::vector<Rect> lidHoles;
    for (const Vec2& b : bolts) lidHoles.push_back(square(b, 2.0));
    for (const Vec2& p : shafts) lidHoles.push_back(square(p, 3.0));
    addPart(s, "lid", gridPlate({Vec2(-34, -24), Vec2(34, 24)}, lidHoles, top, top + lid));
    for (std::size_t b = 0; b < bolts.size(); ++b)
        addPart(s, "bolt-" + std::to_string(b + 1), squareBolt(bolts[b], 2.0 - c, 4.0, 10, top + lid, top + lid + 3));
    const char* side[2] = {"a", "b"};
    for (int k = 0; k < 2; ++k) {
        const Vec2& p = shafts[k];
        std::vector<Polytope> shaft = squareBolt(p, 3.0 - c, 5.0, 4, 34, 38);  // the collar: a head under the lid
        shaft.push_back(block(Vec3(p.x() - 3 + c, p.y() - 3 + c, 38), Vec3(p.x() + 3 - c, p.y() + 3 - c, 48)));
        addPart(s, std::string("shaft-") + side[k], shaft);
        addPart(s, std::string("bearing-low-") + side[k], squareRing(p, 5.0, 3.0, 4, 10));
        addPart(s, std::string("bearing-high-") + side[k], squareRing(p, 5.0, 3.0, 26, 32));
        // Gear: a hub with the shaft's hole and four teeth towards the other gear, interleaved with its teeth.
        const double dir = k == 0 ? 1.0 : -1.0;
        std::vector<Polytope> gear = squareRing(p, 8.0, 3.0, 14, 20);
        const double tipStart = p.x() + dir * 8.0, tipEnd = dir * (k == 0 ? 2.0 : 2.0);
        const double y0s[2][4] = {{-8, -4, 0, 4}, {-6 + c, -2 + c, 2 + c, 6 + c}};
        for (double y0 : y0s[k]) {
            const double y1 = y0 + (k == 0 ? 2.0 : 2.0 - 2 * c);
            gear.push_back(block(Vec3(std::min(tipStart, tipEnd), y0, 14), Vec3(std::max(tipStart, tipEnd), y1, 20)));
        }
        addPart(s, std::string("gear-") + side[k], gear);
    }
    for (std::size_t b = 0; b < bolts.size(); ++b) pull(s, "bolt-" + std::to_string(b + 1), Vec3::UnitZ(), 50);
    pull(s, "lid", Vec3::UnitZ(), 50);
    for (const char* k : side) pull(s, std::string("shaft-") + k, Vec3::UnitZ(), 60);
    for (const char* k : side) pull(s, std::string("bearing-high-") + k, Vec3::UnitZ(), 60);
    for (const char* k : side) pull(s, std::string("gear-") + k, Vec3::UnitZ(), 60);
    for (const char* k : side) pull(s, std::string("bearing-low-") + k, Vec3::UnitZ(), 60);
    return s;
}

const std::vector<AssemblyInfo>& builtinAssemblies() {
    static const std::vector<AssemblyInfo> list = {
        {"nested-boxes", "three lidded boxes nested in each other: the order is forced (6 parts)", [] { return nestedBoxes(); }},
        {"flange", "a flange, a gasket and eight bolts on a base plate (11 parts)", [] { return boltedFlange(); }},
        {"gearbox", "housing, lid, four bolts, two shafts with meshing gears and four bearings (14 parts)",
         [] { return gearbox(); }},
        {"burr", "a six-piece burr: only the key piece moves first", [] { return burr(); }},
        {"stack-10", "a 10-part bolted stack (stack-N: N = 2..100)", [] { return boltedStack(10); }},
        {"tower-10", "a 10-part interlocking tower (tower-N: N = 2..100)", [] { return interlockingTower(10); }},
    };
    return list;
}

MultiPartScenario makeAssembly(const std::string& name) {
    for (const auto& a : builtinAssemblies())
        if (a.name == name) return a.make();
    for (const char* family : {"stack-", "tower-"}) {
        const std::string prefix = family;
        if (name.rfind(prefix, 0) != 0) continue;
        const std::string digits = name.substr(prefix.size());
        if (digits.empty() || digits.size() > 3 || digits.find_first_not_of("0123456789") != std::string::npos ||
            std::stoi(digits) < 2 || std::stoi(digits) > 100)
            throw InputError("--builtin", "\"" + name + "\": N must be 2..100", "e.g. " + prefix + "80");
        const int n = std::stoi(digits);
        MultiPartScenario s = prefix == "stack-" ? boltedStack(n) : interlockingTower(n);
        s.scene->name = name;
        return s;
    }
    std::string names;
    for (const auto& a : builtinAssemblies()) names += (names.empty() ? "" : ", ") + a.name;
    throw InputError("--builtin", "unknown assembly \"" + name + "\"", "known: " + names + ", stack-N, tower-N");
}

}  // namespace unbolt::assets
