#pragma once
// The built-in disassembly scenarios (all in mm), by name: eight straight pulls, four whose passage bends
// (no straight translation extracts the part; translation still does) and four that need rotation (no
// translation at all extracts the part: bayonet, nut, key, L-bracket; assets/rotation_scenarios.cpp).
//
// Every part is a union of exact convex pieces. Each generator takes the scenario's clearance (the
// radial gap of its narrowest passage) and returns the scene in assembled pose with a reference
// extraction path known by construction. Each scene's penetration tolerance is set to clearance / 10:
// the generic default 1e-3 L would be of the order of these clearances (L ~ 40-100 mm) and would open
// the very passages under study.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/Scene.h"

namespace unbolt::assets {

struct Scenario {
    std::shared_ptr<Scene> scene;
    /// Translations of the moving part, piecewise linear, starting at zero, ending in the
    /// "disassembled" goal. Every straight segment is collision-free. For a scenario that needs rotation,
    /// the translations of referencePoses (not a path by themselves: use referencePoses).
    std::vector<Eigen::Vector3d> referencePath;
    /// The reference path as poses (Scene.h convention: rotation about the moving part's bounding-box
    /// centre), segments interpolated as OMPL's SE(3) does (linear translation, slerp, each turn below
    /// 180 degrees); with zero rotation for the translation-only scenarios.
    std::vector<Pose> referencePoses;
    /// Whether no translation (straight or not) extracts the part: the scene is planned in SE(3).
    bool rotationRequired = false;
    double clearance = 0.0;  ///< the narrowest passage's radial clearance (mm)
    /// Length of the narrow passage: how far along the reference path the part stays captive (it
    /// cannot leave the path sideways by more than about the clearance).
    double passageLength = 0.0;
};

struct ScenarioInfo {
    std::string name, summary;
    double defaultClearance, maxClearance;  ///< mm; clearance must be in (0, maxClearance]
    std::function<Scenario(double clearance)> make;
    bool rotationRequired = false;  ///< see Scenario::rotationRequired
    /// The tightest clearance (mm) a puzzle is built, tested and benchmarked at; 0 for the other built-ins.
    double tightestClearance = 0.0;
};

/// socket, eye-bolt, u-bolt, motor-flange, gear-reducer, t-bolt, ring-bolt, cross-pin (straight pulls);
/// slide-lift, dog-leg, snap-fit, s-bore (bending passages, assets/bent_passages.cpp); bayonet, nut-bolt,
/// key-lock, l-bracket (rotation required, assets/rotation_scenarios.cpp).
const std::vector<ScenarioInfo>& builtinScenarios();

/// The twisting puzzles, a family of their own (assets/puzzle_*.cpp): alpha (two interlocked bent tubes),
/// trap (a rod in a closed shell with one funnel exit), buzz-wire (a ring on a wire with four bends), twisted-slot
/// (a flat part through a slot whose section turns). Each needs a long sequence of coupled turns and slides, in
/// SE(3); no straight pull, single turn or helix from the start extracts the part. They are not among
/// builtinScenarios(): the loops over "every built-in" (tests, `bench --scenarios all`) leave them out, and
/// `plan`, `export`, `info` and `bench` take them by name (`bench --scenarios puzzles` runs them all).
const std::vector<ScenarioInfo>& puzzleScenarios();

/// The entry of a scenario of either list by name, or nullptr.
const ScenarioInfo* findScenario(const std::string& name);

/// Finds a scenario (built-in or puzzle) by name; unset clearance = its default. Throws InputError for an unknown name
/// (listing the known ones) or a clearance outside (0, maxClearance] (naming the limit).
Scenario makeScenario(const std::string& name, std::optional<double> clearance = {});

/// Length of a piecewise linear path.
double pathLength(const std::vector<Eigen::Vector3d>& path);
/// Largest rotation angle (radians) of any pose from the identity.
double maxRotationAngle(const std::vector<Pose>& path);

}  // namespace unbolt::assets
