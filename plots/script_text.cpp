#include "plots/script_text.h"

#include "plots/log_range.h"
#include "plots/series_rows.h"
#include "plots/text.h"

#include <fmt/format.h>

namespace tribo::plots::detail {

namespace {

constexpr const char* size = "size 1000,700";
constexpr const char* font = "font \",12\"";  // gnuplot's default face, 12 pt: no font name to miss

std::string header(const Figure& f) {
    std::string s = "# tribo figure " + one_line(f.name) + (f.title.empty() ? "" : ": " + one_line(f.title)) + "\n";
    s += "# Renders " + f.name + ".png (pngcairo) and " + f.name + ".svg from the data below:\n";
    s += "# run `gnuplot " + f.name + ".gp` in this folder. The same numbers are in " + f.name + ".csv.\n";
    s += "# Datablock columns: x y y_low y_high (NaN: not given by the series).\n";
    s += "# x: " + one_line(f.x_label) + "\n# y: " + one_line(f.y_label) + "\n";
    s += "if (!exists(\"png_file\")) png_file = " + gnuplot_string(f.name + ".png") + "\n";
    s += "if (!exists(\"svg_file\")) svg_file = " + gnuplot_string(f.name + ".svg") + "\n\n";
    return s;
}

std::string datablocks(const Figure& f) {
    std::string s;
    for (std::size_t k = 0; k < f.series.size(); ++k) {
        const Series& series = f.series[k];
        s += fmt::format("$s{} << EOD\n# {} ({})\n", k, one_line(series.label), style_name(series.style));
        for (const Row& r : series_rows(series))
            s += number(r[0]) + " " + number(r[1]) + " " + number(r[2]) + " " + number(r[3]) + "\n";
        s += "EOD\n";
    }
    return s + "\n";
}

// The values a log axis must show: every drawn coordinate on it, and the text labels'.
std::vector<double> drawn_values(const Figure& f, char a) {
    std::vector<double> v;
    for (const Series& s : f.series) {
        if (a == 'x') {
            v.insert(v.end(), s.x.begin(), s.x.end());
            continue;
        }
        if (s.style != Style::band) v.insert(v.end(), s.y.begin(), s.y.end());
        if (s.style == Style::band || s.style == Style::y_error_bars) {
            v.insert(v.end(), s.y_low.begin(), s.y_low.end());
            v.insert(v.end(), s.y_high.begin(), s.y_high.end());
        }
    }
    for (const TextLabel& l : f.labels) v.push_back(a == 'x' ? l.x : l.y);
    return v;
}

std::string axis(const Figure& f, char a) {
    const bool log = a == 'x' ? f.log_x : f.log_y;
    const std::string& label = a == 'x' ? f.x_label : f.y_label;
    std::string s;
    if (!label.empty()) s += fmt::format("set {}label {} noenhanced\n", a, gnuplot_string(label));
    if (!log) return s;
    const LogRange r = log_range(drawn_values(f, a));
    s += fmt::format("set logscale {0} 10\nset {0}range [{1}:{2}]\n", a, number(r.lo), number(r.hi));
    if (r.ticks.empty()) return s + fmt::format("set format {} \"10^{{%L}}\"\n", a);
    s += fmt::format("set {}tics (", a);
    for (std::size_t k = 0; k < r.ticks.size(); ++k) s += (k ? ", " : "") + number(r.ticks[k]);
    return s + fmt::format(")\nset format {} \"%.0t×10^{{%T}}\"\n", a);  // every tick is m x 10^k
}

std::string categories(const Figure& f) {
    if (f.x_tick_labels.empty()) return "";
    std::string s = "set xtics (";
    for (std::size_t k = 0; k < f.x_tick_labels.size(); ++k)
        s += (k ? ", " : "") + gnuplot_string(f.x_tick_labels[k]) + " " + std::to_string(k);
    s += ") rotate by 30 right noenhanced nomirror\n";
    s += fmt::format("set xrange [-0.5:{}]\n", number(static_cast<double>(f.x_tick_labels.size()) - 0.5));
    return s;
}

std::string settings(const Figure& f) {
    std::string s = "set encoding utf8\n";
    if (!f.title.empty()) s += "set title " + gnuplot_string(f.title) + " noenhanced\n";
    s += axis(f, 'x') + axis(f, 'y') + categories(f);
    // Room between the data and the frame on linear axes, so that points on the extremes stay
    // visible (log axes have padded ranges instead; a categorical axis has its own range).
    const bool pad_x = !f.log_x && f.x_tick_labels.empty(), pad_y = !f.log_y;
    s += fmt::format("set offsets {0}, {0}, {1}, {1}\n", pad_x ? "graph 0.03" : "0", pad_y ? "graph 0.05" : "0");
    s += "set grid xtics ytics lc rgb \"#c8c8c8\" lw 1 dt 3\n";
    s += "set key outside center bottom horizontal Left reverse samplen 2 spacing 1.2 maxrows 2\n";
    s += "set errorbars 2\n";
    s += "set border lw 1.5\n";
    for (std::size_t k = 0; k < f.labels.size(); ++k)
        s += fmt::format("set label {} {} at first {}, first {} left offset 0.5, 0.5 noenhanced front\n", k + 1,
                         gnuplot_string(f.labels[k].text), number(f.labels[k].x), number(f.labels[k].y));
    return s + "\n";
}

std::string element(const Series& series, std::size_t k) {
    const std::string data = fmt::format("$s{}", k);
    const std::string colour = fmt::format("lc {}", k + 1);
    const std::string title = series.label.empty() ? "notitle" : "title " + gnuplot_string(series.label) + " noenhanced";
    switch (series.style) {
        case Style::points: return fmt::format("{} using 1:2 with points pt 7 ps 1.2 {} {}", data, colour, title);
        case Style::lines: return fmt::format("{} using 1:2 with lines lw 2 {} {}", data, colour, title);
        case Style::linespoints:
            return fmt::format("{} using 1:2 with linespoints pt 7 ps 1 lw 2 {} {}", data, colour, title);
        case Style::y_error_bars:
            return fmt::format("{} using 1:2:3:4 with yerrorbars pt 7 ps 1 lw 1.5 {} {}", data, colour, title);
        case Style::band:
            return fmt::format("{} using 1:3:4 with filledcurves fs transparent solid 0.3 noborder {} {}", data,
                               colour, title);
    }
    return "";
}

std::string plot_command(const Figure& f) {
    std::string s = "plot ";
    bool first = true;
    for (const bool bands : {true, false})  // bands first: they stay behind everything else
        for (std::size_t k = 0; k < f.series.size(); ++k)
            if ((f.series[k].style == Style::band) == bands) {
                s += (first ? "" : ", \\\n     ") + element(f.series[k], k);
                first = false;
            }
    return s + "\n";
}

}  // namespace

std::string script_text(const Figure& f) {
    std::string s = header(f) + datablocks(f) + settings(f);
    s += fmt::format("set terminal pngcairo {} enhanced {} background \"#ffffff\"\n", size, font);
    s += "set output png_file\n" + plot_command(f) + "set output\n\n";
    s += fmt::format("set terminal svg {} fixed enhanced {} background \"#ffffff\"\n", size, font);
    s += "set output svg_file\nreplot\nset output\n";
    return s;
}

}  // namespace tribo::plots::detail
