#include "assets/PegInBore.h"

#include "assets/Primitives.h"
#include "core/Errors.h"

namespace unbolt::assets {

std::shared_ptr<Scene> makePegInBore(const PegInBoreOptions& o) {
    if (!(o.boreRadius > 0) || !(o.boreLength > 0) || !(o.unit > 0))
        throw InputError("peg-in-bore", "bore radius, bore length and unit must be positive", "pass positive sizes");
    if (!(o.clearance > 0) || o.clearance >= o.boreRadius)
        throw InputError("peg-in-bore", "clearance must be in (0, boreRadius)", "pass a smaller clearance");
    if (o.segments < 6) throw InputError("peg-in-bore", "need at least 6 segments", "pass segments >= 6");
    const double r = o.boreRadius;
    PartBuilder peg("peg");
    peg.add(cylinder(o.segments, r - o.clearance, RadiusKind::Inscribed, -r, o.boreLength + r));
    PartBuilder block("block");
    block.add(plateWithHoles(rectangle(Vec2(-4 * r, -4 * r), Vec2(4 * r, 4 * r)),
                             {roundHole(Vec2::Zero(), r, o.segments)}, 0.0, o.boreLength));
    auto scene = std::make_shared<Scene>();
    scene->name = "peg-in-bore";
    scene->units = o.unit == 1.0 ? "mm" : (o.unit == 0.001 ? "m" : "scaled mm");
    scene->parts.push_back(peg.build(o.unit));
    scene->parts.push_back(block.build(o.unit));
    scene->penetrationTolerance = 0.1 * o.clearance * o.unit;
    return scene;
}

}  // namespace unbolt::assets
