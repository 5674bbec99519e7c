#pragma once
// A figure as plain data, and write_figure(), which turns it into four files beside each other:
//
//   DIR/NAME.csv  the data: '#' comment lines (figure, title, axes as labelled), then the header
//                 series,x,y,y_low,y_high and one row per point; series is the legend entry (quoted)
//   DIR/NAME.gp   the gnuplot script, with the same numbers inline as datablocks ($s0 << EOD ...);
//                 `cd DIR && gnuplot NAME.gp` renders NAME.png and NAME.svg again
//   DIR/NAME.png  pngcairo, 1000x700, gnuplot's default font face
//   DIR/NAME.svg  svg, 1000x700
//
// Numbers are written in the shortest text that reads back to the same double (fmt's "{}"), so
// the CSV and the script hold the exact inputs (better than %.9e); a column that does not apply
// to a series (y of a band, y_low/y_high of points or lines when not given) is written NaN.
//
// Values are in SI units; the caller puts the unit names into the axis labels ("time (s)").
// All caller text (title, axis labels, legend entries, text labels, tick labels) is shown
// literally, not as gnuplot markup: write m² or µm as UTF-8 rather than m^2.
//
// Drawing: series are drawn in their order, except that bands are drawn first so that they stay
// behind the points and lines; colours follow the series index (gnuplot's default line types).
// Linear axes leave a margin around the data; log axes get a padded range and ticks labelled 10^k
// (m×10^k ticks when the data span less than about a decade). With x_tick_labels the x axis is
// categorical: tick k is at x = k, range [-0.5, n - 0.5] (offsets such as k ± 0.1 are allowed).
//
// Failures throw std::runtime_error naming the figure and DIR/NAME.*, and leave no file behind:
// an empty figure or a series without points, series whose vectors differ in length, a y_low
// above its y_high, a NaN or infinity in any vector given, a non-positive value on a log
// axis, a name that is not a plain file stem, a DIR that is missing or unwritable, a DIR/NAME.*
// that exists but is not a file, gnuplot missing or failing, or an output that does not validate
// (is_png, is_svg). Every file is first written under a temporary name in DIR and renamed into
// place only when all four are complete; files of the same names are replaced (and put back if a
// rename fails).
//
// Differences from the first sketch of this API, and why:
//   - write_figure takes the gnuplot program as an optional third argument (a path, or a name
//     looked up in PATH), so that tests and machines with gnuplot elsewhere can name it. It is
//     run as `PROGRAM -d` (default settings: a user's ~/.gnuplot cannot change the figure).
//   - dir is a std::filesystem::path (a std::string converts to it implicitly).
#include <filesystem>
#include <string>
#include <vector>

namespace tribo::plots {

enum class Style {
    points,
    lines,
    linespoints,
    y_error_bars,  // y with bars from y_low to y_high (capped)
    band,          // filled area between y_low and y_high (transparent); y is not drawn
};

struct Series {
    std::string label;  // legend entry; also names the series in errors and in the CSV
    Style style = Style::points;
    std::vector<double> x, y;            // band: y may be empty (then written NaN)
    std::vector<double> y_low, y_high;   // required for y_error_bars and band; optional
                                         // otherwise (then written to the data, not drawn)
};

struct TextLabel {
    double x, y;  // in the data coordinates of the axes
    std::string text;
};

struct Figure {
    std::string name;  // file stem: letters, digits, '-', '_', '.'; not starting with '.'
    std::string title, x_label, y_label;
    bool log_x = false, log_y = false;
    std::vector<std::string> x_tick_labels;  // optional categorical x axis: tick k at x = k,
                                             // labels rotated; not with log_x
    std::vector<TextLabel> labels;
    std::vector<Series> series;
};

struct WrittenFigure {
    std::string csv, script, png, svg;  // the paths written (DIR/NAME.csv, .gp, .png, .svg)
};

WrittenFigure write_figure(const Figure& f, const std::filesystem::path& dir,
                           const std::string& gnuplot_program = "gnuplot");

}  // namespace tribo::plots
