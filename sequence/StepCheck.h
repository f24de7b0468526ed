#pragma once
// The verdict on one step of a whole disassembly, built from the parts near its path only: a present part
// whose box the swept box of the moving part does not reach cannot touch it anywhere along the path, so the
// check on the pieces and the original triangles of the parts it reaches decides the step as a check on every
// present part would, at a cost that does not grow with the number of parts present.
#include <cstdint>
#include <vector>

#include "core/PathCheck.h"
#include "sequence/Assembly.h"

namespace unbolt::sequence {

/// A box holding every point of `part` at every pose along `path` (poses relative to assembled about
/// `center`, the part's rotation centre; `radius`: its points' largest distance from it): the moving box swept
/// along the translations, or, where the path turns, the ball of `radius` about the swept centre.
Aabb sweptBox(const Aabb& partBox, const Eigen::Vector3d& center, double radius, const std::vector<Pose>& path);

/// The parts among `others` whose boxes (assembly.boxes) come within `pad` of `box`.
std::vector<std::size_t> partsNear(const MultiPartAssembly& assembly, const std::vector<std::size_t>& others,
                                   const Aabb& box, double pad);

struct StepVerdict {
    PathCheckResult pieces, triangles;
    Eigen::Vector3d rotationCenter = Eigen::Vector3d::Zero();
    std::uint64_t checks = 0;      ///< collision queries of the check's problem
    std::size_t partsChecked = 0;  ///< parts the check was built over besides the moving one
    bool local = false;            ///< built over the parts near the path (false: over every present part)
};

/// Checks `path` of `part` among `others` (the parts present) on the pieces and on the original triangles.
/// When the part's last posed box is clear of the box of every present part (the hulls are then apart and no
/// box holds the other: Assemble-Them-All's "disassembled" on all of them), the path ends disassembled, the
/// check is built over the parts whose boxes its swept box meets, and the walk stops where the part, translating,
/// leaves the last box it meets for good (the tail beyond comes within the tolerance of no part). Otherwise
/// (or when no part is near) the whole path is checked over every present part.
StepVerdict checkStepPath(const MultiPartAssembly& assembly, std::size_t part, const std::vector<std::size_t>& others,
                          const std::vector<Pose>& path);

}  // namespace unbolt::sequence
