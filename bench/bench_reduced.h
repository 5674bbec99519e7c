#pragma once
// `tribo bench reduced`: wall time of the population balance for all fifteen samples with their
// three parameter sets (one replicate each, one thread), reading the shipped or given DEM
// statistics, and the ratio to the DEM's recorded wall times for the same samples (summary.csv of
// each result folder). Figures only, no asserts.
#include "study/core/context.h"

#include <string>

namespace tribo::bench {
struct BenchReducedOptions {
    std::string dem_dir;
    int repeats = 20;
};

void run_bench_reduced(const study::Context& ctx, const BenchReducedOptions& o);
}
