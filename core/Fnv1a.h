#pragma once
// 64-bit FNV-1a over raw bytes: the stable hash of meshes (decomposition cache keys) and planner trees
// (determinism fingerprints).
#include <cstddef>
#include <cstdint>

namespace unbolt {

struct Fnv1a {
    std::uint64_t value = 1469598103934665603ull;
    void mix(const void* data, std::size_t n) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) value = (value ^ bytes[i]) * 1099511628211ull;
    }
};

}  // namespace unbolt
