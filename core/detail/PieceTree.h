#pragma once
// Private to core/: the bounding-volume tree over the fixed pieces that CollisionChecker queries walk.
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <array>
#include <memory>
#include <vector>

namespace unbolt::detail {

/// A bounding-volume tree over convex pieces. Each node bounds its pieces' points by an axis-aligned box and by
/// up to four slabs, ranges [lo, hi] of n . x: along the area-weighted mean normal n of their faces (a curved
/// wall's triangles lie in a thin slab, its sagitta, while their box is as thick as they are wide), and, for an
/// inner node, along the principal axes of its points (an oriented box: a fan of long thin cap triangles,
/// whose boxes all reach the fan's centre, is told apart from a part beside its rim in a few nodes). Median
/// splits, O(P log P) to build. Any slab is a sound bound: every point of every piece of the node lies in it.
class PieceTree {
public:
    struct Slab {
        btVector3 normal;  ///< unit
        double lo = 0, hi = 0;
    };
    struct Node {
        btVector3 min, max;
        std::array<Slab, 4> slabs;
        int slabCount = 0;
        int exactSlabs = 0;  ///< the first this many (the mean-normal slab) are tested with the piece's own extent,
                             ///< the principal axes with its box's
        int left = -1, right = -1;  ///< children, or -1 for a leaf
        int piece = -1;             ///< a leaf's piece
    };

    void build(const std::vector<std::unique_ptr<btConvexHullShape>>& shapes);

    bool empty() const { return nodes_.empty(); }
    int size() const { return static_cast<int>(nodes_.size()); }
    const Node& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }

private:
    int build(std::vector<int>& order, int begin, int end);

    const std::vector<std::unique_ptr<btConvexHullShape>>* shapes_ = nullptr;
    std::vector<btVector3> centroids_, normals_, units_;
    std::vector<int> facet_, stamp_;  ///< each piece's facet (-1: not flat); scratch marks while splitting
    int stampRound_ = 0;
    std::vector<Node> nodes_;
};

}  // namespace unbolt::detail
