#pragma once
// Straight pulls of a part out of the parts still present, along 26 directions (the coordinate axes, the face
// and the body diagonals): which pulls are free, and which part stops each blocked one (a directional blocking
// graph). Pair collision structures (one part against one other) are built once per pair and kept for the whole
// sequence, whatever else is removed.
#include <Eigen/Core>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "core/CollisionChecker.h"
#include "sequence/Assembly.h"

namespace unbolt::sequence {

struct FreePull {
    Eigen::Vector3d direction;  ///< unit
    double length = 0.0;        ///< translation that takes the part past every present part's box
};

struct BlockingReport {
    std::vector<FreePull> free;         ///< free straight pulls, shortest first
    std::vector<std::size_t> blockers;  ///< parts that stop some blocked pull (sorted, unique)
};

class BlockingAnalysis {
public:
    explicit BlockingAnalysis(const MultiPartAssembly& assembly);
    BlockingAnalysis(const BlockingAnalysis&) = delete;
    BlockingAnalysis& operator=(const BlockingAnalysis&) = delete;

    /// The straight pulls of `part` among the parts with present[i] true (part itself excluded).
    BlockingReport analyse(std::size_t part, const std::vector<bool>& present);
    /// How far `part` translates along unit `dir` from the assembled pose before a piece pair gets deeper than the
    /// tolerance (conservative advancement on their pieces), up to `limit` (returned when nothing is hit before it).
    double pullTravel(std::size_t part, std::size_t other, const Eigen::Vector3d& dir, double limit);
    /// Deepest penetration of two parts' pieces at the assembled pose.
    double startDepth(std::size_t part, std::size_t other);
    /// Pair structures built so far (each pair at most once).
    std::size_t structuresBuilt() const { return built_; }
    /// The 26 directions.
    static const std::vector<Eigen::Vector3d>& directions();

private:
    const CollisionChecker& pair(std::size_t part, std::size_t other);

    const MultiPartAssembly& assembly_;
    std::vector<Aabb> boxes_;
    std::map<std::pair<std::size_t, std::size_t>, std::unique_ptr<CollisionChecker>> pairs_;
    std::size_t built_ = 0;
};

}  // namespace unbolt::sequence
