#pragma once
// `tribo separate CASE --dem DIR --separator FILE`: a DEM result's particles through a free-fall
// separator (study/design/separation.h).
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
void add_separate_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
