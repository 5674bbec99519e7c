#pragma once
// The gnuplot script of a figure: its data once, as datablocks, then the settings and one plot
// command rendered to pngcairo and to svg. The output files are the variables png_file and
// svg_file, which default to NAME.png and NAME.svg in gnuplot's working folder; write_figure
// sets them to temporary names before it loads the script.
#include "plots/figure.h"

#include <string>

namespace tribo::plots::detail {

std::string script_text(const Figure& f);  // assumes check_figure() passed

}  // namespace tribo::plots::detail
