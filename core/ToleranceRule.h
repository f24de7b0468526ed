#pragma once
// The default penetration tolerance, derived from the assembly itself so that it cannot open the passage.
#include <string>

#include "core/Scene.h"

namespace unbolt {

struct DerivedTolerance {
    double tolerance = 0.0;   ///< absolute, scene units
    double clearance = 0.0;   ///< the estimated clearance: half the smallest free play (span) found
    std::string rule;         ///< one line for `info`
};

/// Fraction of the estimated clearance taken as the default tolerance.
constexpr double kToleranceOfClearance = 0.1;
/// A probed direction's play overestimates the clearance by up to 1 / cos of its angle to the contact
/// normal (about 1.5 % with kFibonacciDirections); this margin keeps the tolerance below a tenth.
constexpr double kToleranceMargin = 0.95;
/// Directions of a Fibonacci hemisphere probed besides the cube axes and the part's principal axes.
constexpr int kFibonacciDirections = 64;

/// The default tolerance rule. From the assembled pose the moving part is translated along +d and -d until
/// its triangles touch the fixed parts' triangles (conservative advancement on the exact pieces: closed convex
/// components whole, every other triangle a flat piece; CollisionChecker::freeTravel), for d in the 13 symmetry axes of a cube
/// (coordinate axes, face and body diagonals), the moving part's 3 principal axes and kFibonacciDirections
/// more;
/// the play along d is the sum of both travels (the same whether the part rests on a wall or is centred).
/// The clearance estimate is half the smallest play, the tolerance kToleranceMargin x kToleranceOfClearance
/// of it, clamped to
/// [1e-7 L, 1e-3 L]. A direction along which the part cannot move either way (touching on both sides) is
/// skipped and the rule text says so; a part that cannot move along any probed direction (touching all round,
/// or a penetrating start) gets 1e-3 L and a rule text that says so. Uses only the triangle meshes, so it does
/// not depend on any decomposition, and scales with the assembly (mm and m alike).
DerivedTolerance deriveTolerance(const Scene& scene);

}  // namespace unbolt
