#pragma once
// FNV-1a (64-bit) over raw bytes: the benchmarks' check that two runs, or two SIMD paths, gave
// the same bits.
#include <cstddef>
#include <cstdint>

namespace tribo::numerics {

struct ByteDigest {
    std::uint64_t h = 1469598103934665603ull;
    void add(const void* p, std::size_t n) {
        const unsigned char* b = static_cast<const unsigned char*>(p);
        for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
    }
};

}  // namespace tribo::numerics
