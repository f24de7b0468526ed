#pragma once
// Reading a sequence.json back (the output of `unbolt disassemble`): its assembly, state space, tolerance and
// steps, checked field by field, and its steps matched to the parts of an assembly.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sequence/Assembly.h"

namespace unbolt::sequence {

struct RecordedStep {
    std::string part;
    std::vector<std::string> present;  ///< the parts present at the step besides it
    std::vector<Pose> path;            ///< relative to assembled, about rotationCenter
    std::optional<Eigen::Vector3d> rotationCenter;
};

struct RecordedSequence {
    std::string file;      ///< where it was read from (for messages)
    std::string assembly;  ///< "assembly": a built-in name or the folder it was planned on
    bool rotation = false;  ///< "state_space" SE3
    std::optional<double> tolerance;  ///< "penetration_tolerance"
    std::vector<RecordedStep> steps;
};

/// Reads FILE (sequence.json, or a folder holding one). InputError naming the file and the field for a missing or
/// unreadable file, text that is not JSON, no "steps", a step without its part, present parts or path, a pose that
/// is not [x, y, z] (R3) or [x, y, z, qx, qy, qz, qw] (SE3), or a non-finite number.
RecordedSequence readSequenceFile(const std::filesystem::path& file);

struct ReplayStep {
    std::size_t part = 0;
    std::vector<std::size_t> present;
    std::vector<Pose> path;
};

/// The recorded steps in `assembly`'s part numbers. InputError for a part or present part the assembly does not
/// have, a part that comes out twice or is present after it came out, or a rotation centre other than the
/// assembly's (the sequence was planned on other meshes).
std::vector<ReplayStep> matchSteps(const RecordedSequence& recorded, const MultiPartAssembly& assembly);

}  // namespace unbolt::sequence
