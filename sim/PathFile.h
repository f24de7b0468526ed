#pragma once
// Reading a saved path (path.csv as `unbolt plan` writes it) for replay.
#include <string>
#include <vector>

#include "core/Problem.h"

namespace unbolt::sim {

/// Parses path CSV text: a header `x,y,z` (R^3) or `x,y,z,qx,qy,qz,qw` (SE(3)) matching the problem's space, then
/// one state per line (blank lines skipped). Quaternions are normalised (|q| must be within 1e-3 of 1). Throws
/// InputError naming `where:LINE` for a wrong column count, an unparsable or non-finite entry, a state outside the
/// problem's bounds, or a path without states.
std::vector<Pose> parsePathCsv(const std::string& text, const std::string& where, const ExtractionProblem& problem);

/// Reads and parses a file; InputError when it cannot be read.
std::vector<Pose> readPathCsv(const std::string& file, const ExtractionProblem& problem);

/// The path file text: header x,y,z (or x,y,z,qx,qy,qz,qw with rotation), one pose per line, full precision.
std::string formatPathCsv(const std::vector<Pose>& path, bool rotation);

}  // namespace unbolt::sim
