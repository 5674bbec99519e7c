#pragma once
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
// `reduced CASE --dem DIR`: the population balance driven by a DEM run's statistics, beside the
// DEM's own bulk charge and the experiment.
void add_reduced_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
