#pragma once
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
// tribo crosscheck: our engine against LIGGGHTS on the same cases, over seeds.
void add_crosscheck_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}  // namespace tribo::app
