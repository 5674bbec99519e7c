#pragma once
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
// `fit`: declared unpublished inputs calibrated against the paper's own simulation outputs.
void add_fit_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
