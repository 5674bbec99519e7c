#pragma once
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
// Adds `paper --out DIR`: the main job. For now it runs the verification suite and writes
// DIR/report.md with its tables, the CSVs beside it, and the provenance files.
void add_paper_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
