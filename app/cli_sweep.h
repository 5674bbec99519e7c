#pragma once
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
// `sweep`: the pitch sweep of Section 3.3 (Fig. 6), replicate seeds run in parallel.
void add_sweep_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
