#pragma once
// Which SIMD code evaluates the engine's blocks of contacts and tube queries (pair_batch.h,
// wall_batch.h, tube_batch.h): how many contacts share a vector, and in which instruction set.
// Every path gives bit-identical results (numerics/simd_lanes.h: the same IEEE operations per lane, no fused
// multiply-adds); they differ only in speed.
#include <string_view>

namespace tribo::engine {

enum class LanePath {
    sse2_2,      // two lanes, SSE2 (every x86-64 processor)
    avx2_4,      // four lanes, AVX2 with its 16 vector registers
    avx512vl_4,  // the same four-lane code in the AVX-512VL encoding: 32 vector registers, so that
                 // the contact kernel spills far less to the stack (the vectors stay 256 bits wide,
                 // so the core's clock stays as for AVX2)
    avx512_8,    // eight lanes, AVX-512F (512-bit vectors)
};

int lane_count(LanePath path);
std::string_view lane_path_name(LanePath path);
// True if this processor has the path's instruction set.
bool lane_path_supported(LanePath path);

// The path for a request (EngineSettings::lanes), falling back to what the processor has:
//   0: the default, four lanes in AVX-512VL's registers, else in AVX2's, else two (SSE2);
//   2: SSE2;  4: four lanes in AVX2's 16 registers;  8: AVX-512F (eight lanes), else as 0.
// Four lanes are the default even with AVX-512: on this project's Xeon (Skylake-SP), 512-bit
// arithmetic lowers the core's clock for the whole step, and `tribo bench dem --lanes 4|8`
// measured four lanes 18% faster on the charger and 11% on the dense bed (2026-12-16).
// Processors without that clock penalty may prefer eight.
LanePath lane_path(int requested);

// Every path, in the order of the enum (tests run each one the processor supports).
inline constexpr LanePath all_lane_paths[] = {LanePath::sse2_2, LanePath::avx2_4, LanePath::avx512vl_4,
                                              LanePath::avx512_8};

}  // namespace tribo::engine
