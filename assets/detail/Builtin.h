#pragma once
// Internal: the scenario generators behind builtinScenarios().
#include <string>
#include <vector>

#include "assets/Primitives.h"
#include "assets/Scenarios.h"

namespace unbolt::assets::detail {

Scenario makeSocket(double clearance);
Scenario makeEyeBolt(double clearance);
Scenario makeUBolt(double clearance);
Scenario makeMotorFlange(double clearance);
Scenario makeGearReducer(double clearance);
Scenario makeTBolt(double clearance);
Scenario makeRingBolt(double clearance);
Scenario makeCrossPin(double clearance);
Scenario makeSlideLift(double clearance);
Scenario makeDogLeg(double clearance);
Scenario makeSnapFit(double clearance);
Scenario makeSBore(double clearance);
Scenario makeBayonet(double clearance);
Scenario makeNutBolt(double clearance);
Scenario makeKeyLock(double clearance);
Scenario makeLBracket(double clearance);

/// Scene named `name` from built parts (parts[0] moves), tolerance clearance / 10.
std::shared_ptr<Scene> makeScene(const std::string& name, std::vector<Part> parts, double clearance);

/// Smallest and largest z over a set of pieces.
std::pair<double, double> zRange(const std::vector<Polytope>& pieces);

}  // namespace unbolt::assets::detail
