#pragma once
// `tribo design FILE --out DIR`: a design study of a charger (study/design/design_study.h).
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
void add_design_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
