#pragma once
// What the verdict of a plan says beyond solved / not solved: a path that holds only because the penetration
// tolerance lets the part through the fixed parts.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/Problem.h"

namespace unbolt::cli {

/// A pose deeper than this share of the penetration tolerance counts as deep.
inline constexpr double kDeepPenetrationShare = 0.5;
/// A path deep along at least this share of its length gets a warning.
inline constexpr double kDeepLengthShare = 0.5;
/// Poses sampled along a path at least (more where the final check's step is finer).
inline constexpr double kProfileSamples = 2000;

/// How deep a path runs into the fixed parts (on the convex pieces) along its length.
struct PenetrationProfile {
    double maxDepth = 0.0;     ///< deepest penetration sampled (scene units)
    double threshold = 0.0;    ///< kDeepPenetrationShare x the tolerance
    double deepShare = 0.0;    ///< share of the path's length (moving-point travel) sampled deeper than threshold
    std::size_t posesSampled = 0;
};

/// Samples `path` every max(min(tolerance, motion step), travel / kProfileSamples) of moving-point travel; a
/// stretch between two samples counts as deep when the later one is.
PenetrationProfile penetrationProfile(const ExtractionProblem& problem, const std::vector<Pose>& path);

/// The warning of a solved path deep along at least kDeepLengthShare of its length, naming the depth, the
/// tolerance and its rule and what to do; empty otherwise.
std::string penetrationWarning(const ExtractionProblem& problem, const PenetrationProfile& profile);

/// result.json's "penetration" (the profile) and, when there is one, the warning in "warnings".
void writePenetration(const ExtractionProblem& problem, const std::vector<Pose>& path, nlohmann::json& result);

}  // namespace unbolt::cli
