#pragma once
// The one table both the CSV and the script hold: per point {x, y, y_low, y_high}, NaN for a
// column the series does not give. Also the styles' names as the CSV comment shows them.
#include "plots/figure.h"

#include <array>
#include <vector>

namespace tribo::plots::detail {

using Row = std::array<double, 4>;  // x, y, y_low, y_high

std::vector<Row> series_rows(const Series& s);  // assumes check_figure() passed
const char* style_name(Style style);

}  // namespace tribo::plots::detail
