#pragma once
// sequence.json: the order, and per step the part, its path (poses as in result.json, about rotation_center),
// time, collision checks, the final check, the parts present and the parts that blocked it earlier.
#include <string>

#include "sequence/SequencePlanner.h"

namespace unbolt::sequence {

/// The folder of step k (0-based) under OUT: "steps/01-<part name>" (its path.csv).
std::string stepFolder(std::size_t k, const std::string& partName);

/// The whole sequence.json text (pretty-printed, ends with a newline).
std::string sequenceJson(const MultiPartAssembly& assembly, const SequenceResult& result);

}  // namespace unbolt::sequence
