#pragma once
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
// `dem CASE --out DIR` and `geometry --stl FILE --pitch ANGLE`.
void add_dem_commands(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
