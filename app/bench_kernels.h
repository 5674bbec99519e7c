#pragma once
// `tribo bench kernels`: the pair and wall contact kernels alone, on every SIMD path the
// processor has, with their data in L1 cache (one block of contacts evaluated over and over),
// printing nanoseconds per contact. A quick way to see which path (`--lanes`) suits a machine,
// and what the kernels cost apart from the rest of a DEM step (`tribo bench dem`).
#include "app/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
void add_bench_kernels_command(CLI::App* bench, const Context& ctx, std::function<void()>& action);
}
