// plots/: figures of every style are written as four valid files whose data tables agree with
// each other and with the input numbers.
#define BOOST_TEST_MODULE plots
#include <boost/test/unit_test.hpp>

#include "plots/figure.h"
#include "plots/validate.h"
#include "tests/unit/plots/temp_dir.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <set>
#include <string>

using namespace tribo::plots;
using tribo::plots::testing::TempDir;
namespace fs = std::filesystem;

namespace {

using Rows = std::vector<std::vector<double>>;
const double nan = std::numeric_limits<double>::quiet_NaN();

// The rows the files must hold: {x, y, y_low, y_high} per point, NaN for a column not given.
Rows expected_rows(const Figure& f) {
    Rows rows;
    for (const Series& s : f.series)
        for (std::size_t i = 0; i < s.x.size(); ++i)
            rows.push_back({s.x[i], s.y.empty() ? nan : s.y[i], s.y_low.empty() ? nan : s.y_low[i],
                            s.y_high.empty() ? nan : s.y_high[i]});
    return rows;
}

// Equal text gives equal doubles, so the script and the CSV must agree bit for bit (NaN = NaN).
bool identical(const Rows& a, const Rows& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].size() != b[i].size()) return false;
        for (std::size_t j = 0; j < a[i].size(); ++j)
            if (!(a[i][j] == b[i][j] || (std::isnan(a[i][j]) && std::isnan(b[i][j])))) return false;
    }
    return true;
}

// Relative 1e-9: the files promise at least %.9e (10 significant digits; they write 17).
bool close_to(const Rows& got, const Rows& want) {
    if (got.size() != want.size()) return false;
    for (std::size_t i = 0; i < got.size(); ++i)
        for (std::size_t j = 0; j < 4; ++j) {
            const double g = got[i].at(j), w = want[i].at(j);
            if (std::isnan(w) ? !std::isnan(g) : std::abs(g - w) > 1e-9 * std::abs(w)) return false;
        }
    return true;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// One series of each style, with numbers that need all their digits.
Figure every_style() {
    const double third = 1.0 / 3.0, pi = std::numbers::pi;
    Figure f;
    f.name = "every-style";
    f.title = "every style, one \"quoted\" word";
    f.x_label = "time since entry (s)";
    f.y_label = "charge per particle (C)";
    f.labels = {{1.5, 2.5e-12, "order 2.0"}};
    f.series = {
        {"DEM, mean", Style::points, {0.0, 1.0, 2.0}, {1e-12, third * 1e-12, pi * 1e-12}, {}, {}},
        {"closed form", Style::lines, {0.0, 0.5, 1.0, 1.5, 2.0}, {1e-12, 0.9e-12, 0.7e-12, 0.6e-12, 2.9e-12}, {}, {}},
        {"reduced", Style::linespoints, {0.25, 1.25}, {1.1e-12, 2.2e-12}, {}, {}},
        {"experiment \"95%\"", Style::y_error_bars, {0.5, 1.5}, {2e-12, 3e-12}, {1.5e-12, 2.5e-12}, {2.5e-12, 3.5e-12}},
        {"DEM min-max", Style::band, {0.0, 1.0, 2.0}, {}, {0.5e-12, third * 1e-12, 2e-12}, {1.5e-12, 1e-12, 4e-12}},
    };
    return f;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(figure_files)

BOOST_AUTO_TEST_CASE(every_style_gives_four_valid_files_with_the_same_numbers) {
    TempDir dir;
    const Figure f = every_style();
    const WrittenFigure w = write_figure(f, dir.path());
    BOOST_TEST(w.csv == (dir.path() / "every-style.csv").string());
    BOOST_TEST(w.script == (dir.path() / "every-style.gp").string());
    BOOST_TEST(w.png == (dir.path() / "every-style.png").string());
    BOOST_TEST(w.svg == (dir.path() / "every-style.svg").string());
    const auto names = dir.entries();
    BOOST_TEST((std::set<std::string>(names.begin(), names.end()) ==
                std::set<std::string>{"every-style.csv", "every-style.gp", "every-style.png", "every-style.svg"}));
    BOOST_TEST(is_png(w.png));
    BOOST_TEST(is_svg(w.svg));
    const Rows script = read_script_data(w.script), csv = read_csv_data(w.csv);
    BOOST_TEST(identical(script, csv));
    BOOST_TEST(close_to(csv, expected_rows(f)));
    BOOST_TEST(close_to(script, expected_rows(f)));
}

BOOST_AUTO_TEST_CASE(the_csv_comment_names_the_figure_and_its_axes) {
    TempDir dir;
    const WrittenFigure w = write_figure(every_style(), dir.path());
    const std::string csv = read_text(w.csv);
    BOOST_TEST(csv.find("# figure: every-style\n") == 0u);
    BOOST_TEST(csv.find("# x: time since entry (s)\n") != std::string::npos);
    BOOST_TEST(csv.find("# y: charge per particle (C)\n") != std::string::npos);
    BOOST_TEST(csv.find("\nseries,x,y,y_low,y_high\n") != std::string::npos);
    BOOST_TEST(csv.find("\n\"experiment \"\"95%\"\"\",0.5,2e-12,1.5e-12,2.5e-12\n") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(log_axes_categories_and_text_labels_render) {
    TempDir dir;
    Figure conv;  // a convergence plot: error against step on log-log axes, with its order
    conv.name = "convergence";
    conv.title = "stepper error";
    conv.x_label = "time step (s)";
    conv.y_label = "relative error of delta_max (-)";
    conv.log_x = conv.log_y = true;
    conv.series = {{"stepper", Style::linespoints, {1e-6, 5e-7, 2.5e-7, 1.25e-7}, {4e-4, 1e-4, 2.5e-5, 6.25e-6}, {}, {}}};
    conv.labels = {{2.5e-7, 5e-5, "order 2.0"}};
    const WrittenFigure a = write_figure(conv, dir.path());
    BOOST_TEST(is_png(a.png));
    BOOST_TEST(is_svg(a.svg));
    BOOST_TEST(read_text(a.script).find("set logscale x 10") != std::string::npos);

    Figure narrow = conv;  // less than a decade: explicit m x 10^k ticks, since gnuplot's decade
    narrow.name = "narrow";  // ticks would leave the axis with one label or none
    narrow.series = {{"dA", Style::band, {7e-4, 1e-3, 1.6e-3}, {}, {2e-9, 3e-9, 4e-9}, {3e-9, 5e-9, 6e-9}}};
    narrow.labels.clear();
    const WrittenFigure n = write_figure(narrow, dir.path());
    BOOST_TEST(is_png(n.png));
    BOOST_TEST(read_text(n.script).find("set ytics (2e-09, 3e-09, 4e-09, 5e-09, 6e-09, 7e-09)") != std::string::npos);

    Figure cat;  // a categorical comparison: one tick per sample, DEM range beside experiment
    cat.name = "samples";
    cat.x_label = "sample";
    cat.y_label = "bulk charge (nC/g)";
    cat.x_tick_labels = {"ssss-ptfe-1.59", "ssss-pa66-1.59", "alal-ptfe-0.79"};
    cat.series = {{"DEM min-max", Style::y_error_bars, {-0.1, 0.9, 1.9}, {-3, -2, -1}, {-4, -3, -1.5}, {-2, -1, -0.5}},
                  {"experiment", Style::y_error_bars, {0.1, 1.1, 2.1}, {-2.5, -2.2, -0.9}, {-2.9, -2.6, -1.0}, {-2.1, -1.8, -0.8}}};
    const WrittenFigure b = write_figure(cat, dir.path());
    BOOST_TEST(is_png(b.png));
    BOOST_TEST(is_svg(b.svg));
    BOOST_TEST(read_text(b.script).find("'alal-ptfe-0.79' 2") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_script_alone_renders_the_figure_again) {
    // The .gp is self-contained: copied into an empty folder and run there, it writes NAME.png
    // and NAME.svg next to itself.
    TempDir dir, copy;
    const WrittenFigure w = write_figure(every_style(), dir.path());
    fs::copy_file(w.script, copy.path() / "every-style.gp");
    const std::string cmd = "cd '" + copy.path().string() + "' && gnuplot -d every-style.gp";
    BOOST_TEST(std::system(cmd.c_str()) == 0);
    BOOST_TEST(is_png(copy.path() / "every-style.png"));
    BOOST_TEST(is_svg(copy.path() / "every-style.svg"));
}

BOOST_AUTO_TEST_CASE(writing_again_replaces_the_files) {
    TempDir dir;
    Figure f = testing::small_figure("again");
    write_figure(f, dir.path());
    f.series[0].y = {2.0, 3.0, 5.0};
    const WrittenFigure w = write_figure(f, dir.path());
    BOOST_TEST(dir.entries().size() == 4u);
    BOOST_TEST(read_csv_data(w.csv)[2][1] == 5.0);
}

BOOST_AUTO_TEST_SUITE_END()
