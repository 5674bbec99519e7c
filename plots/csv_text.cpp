#include "plots/csv_text.h"

#include "plots/series_rows.h"
#include "plots/text.h"

namespace tribo::plots::detail {

std::string csv_text(const Figure& f) {
    std::string s = "# figure: " + one_line(f.name) + "\n";
    if (!f.title.empty()) s += "# title: " + one_line(f.title) + "\n";
    s += "# x: " + one_line(f.x_label) + (f.log_x ? " (log axis)" : "") + "\n";
    s += "# y: " + one_line(f.y_label) + (f.log_y ? " (log axis)" : "") + "\n";
    for (std::size_t k = 0; k < f.x_tick_labels.size(); ++k)
        s += "# x = " + std::to_string(k) + ": " + one_line(f.x_tick_labels[k]) + "\n";
    for (const Series& series : f.series)
        s += "# series " + csv_field(series.label) + ": " + style_name(series.style) + "\n";
    s += "# NaN: the series does not give that column\n";
    s += "series,x,y,y_low,y_high\n";
    for (const Series& series : f.series) {
        const std::string label = csv_field(series.label);
        for (const Row& r : series_rows(series))
            s += label + "," + number(r[0]) + "," + number(r[1]) + "," + number(r[2]) + "," + number(r[3]) + "\n";
    }
    return s;
}

}  // namespace tribo::plots::detail
