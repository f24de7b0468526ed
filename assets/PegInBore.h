#pragma once
// The simplest narrow passage: a round peg in a through-bore of a block (core's foundation tests).
#include <memory>

#include "core/Scene.h"

namespace unbolt::assets {

struct PegInBoreOptions {
    double boreRadius = 5.0;   ///< nominal bore radius (mm), the bore's apothem
    double clearance = 0.05;   ///< radial clearance (mm): the peg's apothem is boreRadius - clearance
    double boreLength = 30.0;  ///< block thickness along z (mm)
    double unit = 1.0;         ///< length of one mm in scene units: 1 for a scene in mm, 0.001 for metres
    int segments = 32;         ///< polygon segments of peg and bore (same phase: flats face each other)
};

/// parts[0] "peg": a 2 * (boreRadius - clearance) peg, boreLength + 2 * boreRadius long, centred in the bore
/// (protrudes boreRadius on both sides). parts[1] "block": 8 boreRadius square, boreLength thick, with the
/// through-bore along +z (z from 0 to boreLength), one convex wedge per bore segment.
/// The scene's penetration tolerance is set to clearance / 10 (in scene units): a default of 1e-3 L would
/// exceed the clearance of many of these assemblies and erase the very passage under study.
/// Throws InputError for non-positive sizes or clearance >= boreRadius.
std::shared_ptr<Scene> makePegInBore(const PegInBoreOptions& options = {});

}  // namespace unbolt::assets
