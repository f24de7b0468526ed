#pragma once
// Private to assets/: box-made parts for the multi-part assemblies.
#include <array>
#include <string>
#include <vector>

#include "assets/Assemblies.h"
#include "assets/Primitives.h"

namespace unbolt::assets::detail {

/// An axis-aligned rectangle in the xy-plane, [min, max].
struct Rect {
    Vec2 min, max;
};
Rect square(const Vec2& center, double half);

/// A plate z0..z1 over `outer` minus the rectangular `holes` (through): one box per cell of the grid the
/// rectangles' edges make, holes left out.
std::vector<Polytope> gridPlate(const Rect& outer, const std::vector<Rect>& holes, double z0, double z1);
/// A box from two corners.
Polytope block(const Vec3& min, const Vec3& max);
/// Square-section bolt standing on z0: shank half-width `shank` up to z1, head half-width `head` from z1 to z2.
std::vector<Polytope> squareBolt(const Vec2& at, double shank, double head, double z0, double z1, double z2);
/// A square ring (tube) of outer and inner half-widths around `at`, z0..z1.
std::vector<Polytope> squareRing(const Vec2& at, double outer, double inner, double z0, double z1);

/// Adds a part made of `pieces` to the scenario's scene.
void addPart(MultiPartScenario& s, const std::string& name, const std::vector<Polytope>& pieces);
/// Appends the reference step "pull `part` straight along `dir` by `length`".
void pull(MultiPartScenario& s, const std::string& part, const Vec3& dir, double length);
/// A scenario with an empty scene named `name`, the tolerance clearance / 10, `fixed` staying.
MultiPartScenario emptyScenario(const std::string& name, double clearance, const std::vector<std::string>& fixed);

}  // namespace unbolt::assets::detail
