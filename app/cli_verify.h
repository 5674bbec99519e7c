#pragma once
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
// Adds `verify normal|oblique|convergence|timestep|apparatus`; returns the action to run after parsing.
void add_verify_commands(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
