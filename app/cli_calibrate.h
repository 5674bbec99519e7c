#pragma once
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
// `calibrate`: Eq. 15 fits to the paper's Table 1 (or a user's CSV) and the parameters that follow.
void add_calibrate_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
