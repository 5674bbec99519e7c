#pragma once
// `tribo bench dem|kernels|reduced`: the benchmarks' options (bench/ runs them).
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
void add_bench_commands(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
