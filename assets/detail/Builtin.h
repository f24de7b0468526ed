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

Scenario makeAlphaPuzzle(double clearance);
Scenario makeTrapPuzzle(double clearance);
Scenario makeBuzzWire(double clearance);
Scenario makeTwistedSlot(double clearance);

/// The pose that turns the moving part by `angle` about `axis` through its point `q` (assembled frame)
/// and carries q to `qGoes`: x' = R (x - q) + qGoes, written about the rotation centre c (Scene.h).
Pose turnedAbout(const Scene& scene, const Vec3& axis, double angle, const Vec3& q, const Vec3& qGoes);
/// The same for any rotation: x' = rotation (x - q) + qGoes.
Pose placedAbout(const Scene& scene, const Eigen::Quaterniond& rotation, const Vec3& q, const Vec3& qGoes);

/// A scene that needs rotation (planned in SE(3)): makeScene with rotationAllowed and the passage length.
Scenario rotationScenario(const std::string& name, std::vector<Part> parts, double clearance, double passageLength);

/// A tube along a polyline (a wire, a bent rod): one `segments`-gon prism of circumscribed radius `radius` per
/// leg, each cut at its ends by the mitre planes of its joints (the free ends are cut square). Neighbouring legs
/// meet in the mitre plane (their sections there differ slightly in phase: small notches or overlaps at joints,
/// inside the radius). Given `up`, each leg's section has a face normal across the leg and `up` (so a square
/// tube along a polyline in a plane, up = its normal, keeps two faces parallel to that plane and its joints
/// match); otherwise the section's phase is alongAxis's.
std::vector<Polytope> polylineTube(const std::vector<Vec3>& points, double radius, int segments,
                                   const Vec3& up = Vec3::Zero());

/// Scene named `name` from built parts (parts[0] moves), tolerance clearance / 10.
std::shared_ptr<Scene> makeScene(const std::string& name, std::vector<Part> parts, double clearance);

/// Smallest and largest z over a set of pieces.
std::pair<double, double> zRange(const std::vector<Polytope>& pieces);

}  // namespace unbolt::assets::detail
