#pragma once
// `tribo dem-results --out DIR`: every DEM result `tribo paper` reads, rerun (study/campaigns/dem_results.h).
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
void add_dem_results_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
