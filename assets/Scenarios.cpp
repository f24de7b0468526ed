#include "assets/Scenarios.h"

#include <algorithm>
#include <sstream>

#include "assets/detail/Builtin.h"
#include "core/Errors.h"

namespace unbolt::assets {

namespace detail {

std::shared_ptr<Scene> makeScene(const std::string& name, std::vector<Part> parts, double clearance) {
    auto scene = std::make_shared<Scene>();
    scene->name = name;
    scene->units = "mm";
    scene->parts = std::move(parts);
    scene->rotationAllowed = false;  // the rotation scenarios set it (rotationScene)
    scene->penetrationTolerance = 0.1 * clearance;
    return scene;
}

std::pair<double, double> zRange(const std::vector<Polytope>& pieces) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : pieces)
        for (const auto& f : p.faces)
            for (const auto& v : f) {
                lo = std::min(lo, v.z());
                hi = std::max(hi, v.z());
            }
    return {lo, hi};
}

Scenario rotationScenario(const std::string& name, std::vector<Part> parts, double c, double passageLength) {
    Scenario s;
    s.scene = makeScene(name, std::move(parts), c);
    s.scene->rotationAllowed = true;
    s.passageLength = passageLength;
    return s;
}

Pose turnedAbout(const Scene& scene, const Vec3& axis, double angle, const Vec3& q, const Vec3& qGoes) {
    return placedAbout(scene, Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized())), q, qGoes);
}

Pose placedAbout(const Scene& scene, const Eigen::Quaterniond& rotation, const Vec3& q, const Vec3& qGoes) {
    const Vec3 c = scene.rotationCenter();
    Pose p;
    p.rotation = rotation;
    p.translation = p.rotation * (c - q) + qGoes - c;
    return p;
}

}  // namespace detail

const std::vector<ScenarioInfo>& builtinScenarios() {
    static const std::vector<ScenarioInfo> list = {
        {"socket", "hex socket (OD 16, hex 10 + 2c across flats, 25 long) lifted off a hex bolt head (10 AF, 7 high) "
                   "on a 40x40x5 plate: 7 mm along the axis, c per flat, the hex locks rotation",
         0.1, 1.0, detail::makeSocket},
        {"eye-bolt", "eye bolt (shank 8 x 40, collar 20 x 4, eye 30 outer, wire 6) pulled out of a 40x40x30 block through a bore "
                     "8 + 2c: 30 mm bore",
         0.1, 1.5, detail::makeEyeBolt},
        {"u-bolt", "U-bolt (legs 8 x 50, 40 apart) around a pipe, legs through two 8 + 2c holes of a 60x30x10 plate: "
                   "two parallel 10 mm bores, the pipe inside the U forbids sideways escape",
         0.15, 1.0, detail::makeUBolt},
        {"motor-flange", "motor flange (60 x 8, spigot 30 x 5) lifted off a base plate with a 20 x 40 shaft, four "
                         "6 x 20 studs on a 44 pitch circle and a spigot recess: five parallel passages plus the spigot",
         0.1, 1.0, detail::makeMotorFlange},
        {"gear-reducer", "spur gear (20 teeth, module 2, face 12, bore 12 + 2c, 4 mm keyway) slid off a keyed 12 mm "
                         "shaft while in mesh with a fixed gear (0.2 backlash), in an open-top housing",
         0.05, 0.5, detail::makeGearReducer},
        {"t-bolt", "T-bolt (head 20 x 10 x 6, shank 8 x 25) slid 50 mm along the undercut channel of a T-slot rail "
                   "to its open end (the other end is capped)",
         0.15, 1.0, detail::makeTBolt},
        {"ring-bolt", "ring bolt (shank 10 x 35, collar 18 x 4, ring 40) out of a 30 mm plate: counterbore "
                      "18 + 3c, then bore 10 + 2c",
         0.1, 1.0, detail::makeRingBolt},
        {"cross-pin", "pin 5 x 40 through the cross-bore (5 + 2c) of a 20/14 tube with a fused inner rod: 20 mm of "
                      "cross-bore, open both ways",
         0.05, 0.5, detail::makeCrossPin},
        {"slide-lift", "slider (head 10 x 10 x 6, stem 4 x 4) in a closed channel under an 8 mm lip: slide 30 mm to "
                       "the shaft, then lift 15 mm out (an L passage, c on every wall)",
         0.1, 1.0, detail::makeSlideLift},
        {"dog-leg", "stud (head 10 x 8 x 8, stem 4 x 4 out of a front slot) through a dog-leg channel: 50 mm along x, "
                    "a 16 mm jog, 26 mm out through the end face",
         0.1, 1.0, detail::makeDogLeg},
        {"snap-fit", "latch (head 12 x 10 x 6) held under a catch: press 3 mm in, slide 30 mm, lift 18 mm out "
                     "(the undercut forbids sliding before pressing)",
         0.1, 1.0, detail::makeSnapFit},
        {"s-bore", "shoe (10 x 8 x 6, stem 4 x 4 out of a front slot) through an S-shaped guide of five straight legs: "
                   "40 along x, 14 up, 40 back, 14 up, 61 out (169 mm of bore)",
         0.1, 1.0, detail::makeSBore},
        {"bayonet", "bayonet plug (36-gon 16 x 30, two lugs 3 x 4) in a J-slot socket: push 2 mm down out of the "
                    "notch, turn 40 deg along the groove, pull 24 mm out through the axial channel (c on the lug and bore)",
         0.1, 0.5, detail::makeBayonet, true},
        {"nut-bolt", "12-sided nut (30 across corners, 10.5 high) unscrewed 4 turns off a faceted M20 x 3 thread "
                     "(12 steps a turn): radial play c, axial play c + 0.25 (the step)",
         0.1, 0.4, detail::makeNutBolt, true},
        {"key-lock", "key (shank 2.4, blade 8 x 2.4 x 9.5) turned 90 deg behind a lock's face plate, then pulled "
                     "out through its 8 + 2c x 2.4 + 2c keyway",
         0.1, 0.5, detail::makeKeyLock, true},
        {"l-bracket", "L-bracket (foot 24 x 4, leg 4 x 24, 3 thick) hooked under a plate: lower 3 mm, tilt 45 deg, "
                      "lift 26 mm through a 3 + 2c x 19.8 + 2c slot (the foot is longer than the slot)",
         0.1, 0.5, detail::makeLBracket, true},
    };
    return list;
}

const ScenarioInfo* findScenario(const std::string& name) {
    for (const auto* list : {&builtinScenarios(), &puzzleScenarios()})
        for (const auto& info : *list)
            if (info.name == name) return &info;
    return nullptr;
}

Scenario makeScenario(const std::string& name, std::optional<double> clearance) {
    if (const ScenarioInfo* found = findScenario(name)) {
        const ScenarioInfo& info = *found;
        const double c = clearance.value_or(info.defaultClearance);
        if (!(c > 0.0)) {
            std::ostringstream os;
            os << "clearance " << c << " mm is not positive";
            throw InputError("scenario " + name, os.str(), "pass a clearance in (0, " + std::to_string(info.maxClearance) + "] mm");
        }
        if (c > info.maxClearance) {
            std::ostringstream os;
            os << "clearance " << c << " mm exceeds this scenario's limit of " << info.maxClearance
               << " mm (larger gaps break the part's geometry)";
            throw InputError("scenario " + name, os.str(), "pass a clearance in (0, " + std::to_string(info.maxClearance) + "] mm");
        }
        Scenario s = info.make(c);
        s.clearance = c;
        s.rotationRequired = info.rotationRequired;
        if (s.referencePoses.empty())
            for (const auto& t : s.referencePath) {
                Pose p;
                p.translation = t;
                s.referencePoses.push_back(p);
            }
        if (s.referencePath.empty())
            for (const auto& p : s.referencePoses) s.referencePath.push_back(p.translation);
        return s;
    }
    std::string known;
    for (const auto* list : {&builtinScenarios(), &puzzleScenarios()})
        for (const auto& info : *list) known += (known.empty() ? "" : ", ") + info.name;
    throw InputError("scenario " + name, "unknown built-in scenario", "known scenarios: " + known);
}

double pathLength(const std::vector<Eigen::Vector3d>& path) {
    double len = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
    return len;
}

double maxRotationAngle(const std::vector<Pose>& path) {
    double most = 0.0;
    for (const auto& p : path) most = std::max(most, p.rotation.angularDistance(Eigen::Quaterniond::Identity()));
    return most;
}

}  // namespace unbolt::assets
