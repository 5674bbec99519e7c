#pragma once
// `tribo dem-results --out DIR`: every DEM result `tribo paper` reads, rerun (study/dem_results.h).
#include "study/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
void add_dem_results_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
