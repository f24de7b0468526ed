#pragma once
// What the local scale searches along the tree did (MabRrt::localScaleStats(); planners/mabrrt/LocalScale.cpp).
#include <cstddef>

namespace unbolt::planners::mabrrt {

struct LocalScaleStats {
    std::size_t searches{0};  ///< Alg. 1 runs at frontier nodes where the tree stalled
    std::size_t anchors{0};   ///< of them, with valid samples: the local arms sample there
    std::size_t checks{0};    ///< motion checks of the searches
    std::size_t pulls{0};     ///< pulls of the local arms
    std::size_t valid{0};     ///< of them, valid (a node added)
};

}  // namespace unbolt::planners::mabrrt
