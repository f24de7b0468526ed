#include "planners/TreeFingerprint.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace unbolt::planners {

namespace {
struct Fnv1a {
    std::uint64_t value = 1469598103934665603ull;
    void mix(const void* data, std::size_t n) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) value = (value ^ bytes[i]) * 1099511628211ull;
    }
};
}  // namespace

std::string treeFingerprint(const ompl::base::PlannerData& data, const ompl::base::StateSpacePtr& space) {
    Fnv1a h;
    std::vector<double> reals;
    std::vector<unsigned int> edges;
    for (unsigned int v = 0; v < data.numVertices(); ++v) {
        space->copyToReals(reals, data.getVertex(v).getState());
        h.mix(reals.data(), reals.size() * sizeof(double));
        data.getEdges(v, edges);
        std::sort(edges.begin(), edges.end());
        const std::uint64_t count = edges.size();
        h.mix(&count, sizeof count);
        h.mix(edges.data(), edges.size() * sizeof(unsigned int));
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.value));
    return hex;
}

}  // namespace unbolt::planners
