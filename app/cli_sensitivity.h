#pragma once
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
// `sensitivity`: Morris screening of the declared unpublished inputs on a named subset of the
// samples, resumable from the runs already done.
void add_sensitivity_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
