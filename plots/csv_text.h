#pragma once
// The CSV beside a figure: its data with a '#' comment naming the figure and its axes.
#include "plots/figure.h"

#include <string>

namespace tribo::plots::detail {

std::string csv_text(const Figure& f);  // assumes check_figure() passed

}  // namespace tribo::plots::detail
