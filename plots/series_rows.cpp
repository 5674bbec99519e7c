#include "plots/series_rows.h"

#include <limits>

namespace tribo::plots::detail {

std::vector<Row> series_rows(const Series& s) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto at = [nan](const std::vector<double>& v, std::size_t i) { return v.empty() ? nan : v[i]; };
    std::vector<Row> rows;
    rows.reserve(s.x.size());
    for (std::size_t i = 0; i < s.x.size(); ++i) rows.push_back({s.x[i], at(s.y, i), at(s.y_low, i), at(s.y_high, i)});
    return rows;
}

const char* style_name(Style style) {
    switch (style) {
        case Style::points: return "points";
        case Style::lines: return "lines";
        case Style::linespoints: return "linespoints";
        case Style::y_error_bars: return "y_error_bars";
        case Style::band: return "band";
    }
    return "?";
}

}  // namespace tribo::plots::detail
