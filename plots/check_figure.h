#pragma once
// Everything about a figure that can be wrong before gnuplot runs: its name, its series' lengths
// and values, and values that a log axis or a categorical axis cannot show.
#include "plots/figure.h"

namespace tribo::plots::detail {

// Throws std::runtime_error saying what is wrong (naming the series, the column and the index).
void check_figure(const Figure& f);

}  // namespace tribo::plots::detail
