#pragma once
#include "app/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
// `dem CASE --out DIR` and `geometry --stl FILE --pitch ANGLE`.
void add_dem_commands(CLI::App& app, const Context& ctx, std::function<void()>& action);
}
