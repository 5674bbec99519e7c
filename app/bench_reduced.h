#pragma once
// `tribo bench reduced`: wall time of the population balance for all fifteen samples with their
// three parameter sets (one replicate each, one thread), reading the shipped or given DEM
// statistics, and the ratio to the DEM's recorded wall times for the same samples (summary.csv of
// each result folder). Figures only, no asserts.
#include "app/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
void add_bench_reduced_command(CLI::App* bench, const Context& ctx, std::function<void()>& action);
}
