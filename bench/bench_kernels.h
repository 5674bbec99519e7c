#pragma once
// `tribo bench kernels`: the pair and wall contact kernels alone, on every SIMD path the
// processor has, with their data in L1 cache (one block of contacts evaluated over and over),
// printing nanoseconds per contact. A quick way to see which path (`--lanes`) suits a machine,
// and what the kernels cost apart from the rest of a DEM step (`tribo bench dem`).
#include "study/core/context.h"

#include <string>

namespace tribo::bench {
struct BenchKernelsOptions {
    int rounds = 21;
    long repeats = 10000;
};

void run_bench_kernels(const study::Context& ctx, const BenchKernelsOptions& o);
}
