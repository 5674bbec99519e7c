#pragma once
// A figure of the report: rendered into DIR/figures (CSV, gnuplot script, PNG, SVG) and returned
// as the Markdown that embeds it.
#include "io/result_folder.h"
#include "plots/figure.h"

#include <string>

namespace tribo::study {

std::string embed_figure(const plots::Figure& f, const io::StagedDirectory& dir);

}  // namespace tribo::study
