#pragma once
// `tribo feed CASE --dem DIR...`: bulk charge versus feed rate (study/campaigns/feed_study.h).
#include "study/core/context.h"

#include <CLI/CLI.hpp>

#include <functional>

namespace tribo::app {
void add_feed_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action);
}
