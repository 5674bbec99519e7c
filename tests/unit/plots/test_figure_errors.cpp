// plots/: every way write_figure can fail throws std::runtime_error naming the figure and what is
// wrong, and leaves nothing behind.
#include <boost/test/unit_test.hpp>

#include "plots/figure.h"
#include "plots/staged_files.h"
#include "plots/validate.h"
#include "tests/unit/plots/temp_dir.h"

#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <unistd.h>

using namespace tribo::plots;
using tribo::plots::testing::small_figure;
using tribo::plots::testing::TempDir;
namespace fs = std::filesystem;

namespace {

// The message write_figure throws; fails the test if it returns instead.
std::string error_of(const Figure& f, const fs::path& dir, const std::string& program = "gnuplot") {
    try {
        write_figure(f, dir, program);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    BOOST_ERROR("write_figure returned, but an error was expected");
    return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

BOOST_AUTO_TEST_SUITE(log_axes)

BOOST_AUTO_TEST_CASE(a_non_positive_value_on_a_log_axis_is_an_error_and_writes_nothing) {
    TempDir dir;
    Figure f = small_figure("log-y");
    f.log_y = true;
    f.series[0].y[1] = 0.0;
    const std::string e = error_of(f, dir.path());
    BOOST_TEST_MESSAGE(e);
    BOOST_TEST(has(e, "figure 'log-y'"));
    BOOST_TEST(has(e, "series 'a'"));
    BOOST_TEST(has(e, "y[1] = 0"));
    BOOST_TEST(has(e, "log y axis"));
    BOOST_TEST(dir.entries().empty());

    f = small_figure("log-x");
    f.log_x = true;  // x[0] = 0
    BOOST_TEST(has(error_of(f, dir.path()), "x[0] = 0 cannot be shown on the log x axis"));
    BOOST_TEST(dir.entries().empty());

    f = small_figure("log-bars");
    f.log_y = true;
    f.series[0] = {"bars", Style::y_error_bars, {1, 2}, {1, 2}, {-0.5, 1}, {1.5, 3}};
    BOOST_TEST(has(error_of(f, dir.path()), "y_low[0] = -0.5"));
    BOOST_TEST(dir.entries().empty());

    f = small_figure("log-label");
    f.log_y = true;
    f.series[0].x = {1, 2, 3};
    f.labels = {{2.0, -1.0, "order 2.0"}};
    BOOST_TEST(has(error_of(f, dir.path()), "text label 'order 2.0'"));
    BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_CASE(a_categorical_axis_cannot_be_logarithmic) {
    TempDir dir;
    Figure f = small_figure("cat-log");
    f.series[0].x = {1, 2, 3};
    f.log_x = true;
    f.x_tick_labels = {"a", "b", "c", "d"};
    BOOST_TEST(has(error_of(f, dir.path()), "categorical"));
    BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(output_folder)

BOOST_AUTO_TEST_CASE(a_missing_folder_is_named_and_not_created) {
    TempDir dir;
    const fs::path missing = dir.path() / "no" / "such";
    const std::string e = error_of(small_figure("fig"), missing);
    BOOST_TEST_MESSAGE(e);
    BOOST_TEST(has(e, missing.string()));
    BOOST_TEST(has(e, "does not exist"));
    BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_CASE(a_file_in_place_of_the_folder_is_named) {
    TempDir dir;
    const fs::path file = dir.path() / "plain-file";
    std::ofstream(file) << "not a folder\n";
    const std::string e = error_of(small_figure("fig"), file);
    BOOST_TEST(has(e, file.string()));
    BOOST_TEST(has(e, "not a folder"));
    BOOST_TEST(dir.entries().size() == 1u);
}

BOOST_AUTO_TEST_CASE(an_unwritable_folder_is_named_and_nothing_is_written) {
    if (::geteuid() == 0) {
        // Permission bits do not stop root; /proc refuses new files from everybody.
        const std::string e = error_of(small_figure("tribo-plots-test"), "/proc");
        BOOST_TEST_MESSAGE(e);
        BOOST_TEST(has(e, "/proc/tribo-plots-test.csv"));
        BOOST_TEST(!fs::exists("/proc/tribo-plots-test.csv"));
        return;
    }
    TempDir dir;
    fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
    const std::string e = error_of(small_figure("fig"), dir.path());
    BOOST_TEST_MESSAGE(e);
    BOOST_TEST(has(e, (dir.path() / "fig.csv").string()));
    fs::permissions(dir.path(), fs::perms::owner_all);
    BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_CASE(a_folder_in_place_of_an_output_file_is_named_and_the_old_files_stay) {
    TempDir dir;
    const WrittenFigure old = write_figure(small_figure("fig"), dir.path());
    fs::remove(old.svg);
    fs::create_directory(old.svg);
    Figure f = small_figure("fig");
    f.series[0].y = {7, 8, 9};
    const std::string e = error_of(f, dir.path());
    BOOST_TEST(has(e, old.svg + " exists and is not a regular file"));
    BOOST_TEST(dir.entries().size() == 4u);  // the old csv, gp, png and the folder; no temporaries
    BOOST_TEST(read_csv_data(old.csv)[1][1] == 4.0);  // the old y (the new one is 8)
}

BOOST_AUTO_TEST_CASE(a_failed_rename_puts_the_replaced_files_back) {
    // StagedFiles directly: the second file's temporary cannot exist (its folder is missing), so
    // its rename fails after the first file was replaced; the first must be the old one again.
    TempDir dir;
    const fs::path a = dir.path() / "a.txt", b = dir.path() / "missing" / "b.txt";
    std::ofstream(a) << "old";
    try {
        tribo::plots::detail::StagedFiles files;
        const fs::path ta = files.stage(a);
        files.stage(b);
        std::ofstream(ta) << "new";
        files.commit();
        BOOST_ERROR("commit with a missing temporary: must throw");
    } catch (const std::runtime_error& e) {
        BOOST_TEST(has(e.what(), b.string()));
    }
    std::ifstream in(a);
    std::string text;
    in >> text;
    BOOST_TEST(text == "old");
    BOOST_TEST(dir.entries() == std::vector<std::string>{"a.txt"});
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(series_checks)

BOOST_AUTO_TEST_CASE(mismatched_lengths_name_the_series) {
    TempDir dir;
    Figure f = small_figure("lengths");
    f.series.push_back({"DEM mean", Style::lines, {0, 1, 2}, {1, 2}, {}, {}});
    const std::string e = error_of(f, dir.path());
    BOOST_TEST_MESSAGE(e);
    BOOST_TEST(has(e, "figure 'lengths'"));
    BOOST_TEST(has(e, "series 'DEM mean' (lines): y has 2 values but x has 3"));
    BOOST_TEST(dir.entries().empty());

    f.series[1] = {"experiment", Style::y_error_bars, {0, 1}, {1, 2}, {0.5, 1.5}, {}};
    BOOST_TEST(has(error_of(f, dir.path()), "series 'experiment' (y_error_bars): y_high has 0 values but x has 2"));
    f.series[1] = {"range", Style::band, {0, 1}, {}, {0.5, 1.5, 2.5}, {1, 2}};
    BOOST_TEST(has(error_of(f, dir.path()), "series 'range' (band): y_low has 3 values but x has 2"));
    BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_CASE(empty_figures_and_empty_series_are_errors) {
    TempDir dir;
    Figure f = small_figure("empty");
    f.series.clear();
    BOOST_TEST(has(error_of(f, dir.path()), "figure 'empty'"));
    BOOST_TEST(has(error_of(f, dir.path()), "no series"));
    f.series.push_back({"nothing", Style::points, {}, {}, {}, {}});
    BOOST_TEST(has(error_of(f, dir.path()), "series 'nothing' (points) has no points"));
    BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_CASE(bad_values_and_names_are_errors) {
    TempDir dir;
    Figure f = small_figure("values");
    f.series[0].y[2] = std::numeric_limits<double>::quiet_NaN();
    BOOST_TEST(has(error_of(f, dir.path()), "y[2] = nan is not a finite number"));
    f = small_figure("values");
    f.series[0] = {"bars", Style::y_error_bars, {1}, {1}, {2}, {0.5}};
    BOOST_TEST(has(error_of(f, dir.path()), "y_low[0] = 2 is above y_high[0] = 0.5"));
    f = small_figure("sub/escape");
    BOOST_TEST(has(error_of(f, dir.path()), "not '/'"));
    f = small_figure("");
    BOOST_TEST(has(error_of(f, dir.path()), "no name"));
    f = small_figure("cat");
    f.x_tick_labels = {"a", "b"};  // x = 2 is a third category
    BOOST_TEST(has(error_of(f, dir.path()), "x[2] = 2 is outside the categorical axis"));
    BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(gnuplot_failures)

BOOST_AUTO_TEST_CASE(a_missing_gnuplot_is_named_and_nothing_is_left) {
    TempDir dir;
    const std::string e = error_of(small_figure("no-gnuplot"), dir.path(), "/nonexistent/gnuplot");
    BOOST_TEST_MESSAGE(e);
    BOOST_TEST(has(e, "figure 'no-gnuplot'"));
    BOOST_TEST(has(e, "'/nonexistent/gnuplot' not found"));
    BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_CASE(a_failing_gnuplot_is_reported_and_nothing_is_left) {
    TempDir dir;
    // `false` reads nothing and exits 1, as gnuplot does on an error in a script.
    const std::string e = error_of(small_figure("failing"), dir.path(), "false");
    BOOST_TEST_MESSAGE(e);
    BOOST_TEST(has(e, "exit status 1"));
    BOOST_TEST(dir.entries().empty());
    // `true` exits 0 without drawing anything: the outputs fail validation.
    BOOST_TEST(has(error_of(small_figure("silent"), dir.path(), "true"), "did not write a complete PNG"));
    BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_CASE(text_given_to_gnuplot_is_never_executed) {
    // gnuplot runs `...` inside double-quoted strings: a folder or case name holding one ran a
    // shell command. Every text field carries one here; the command would create `witness`.
    TempDir dir;
    const fs::path witness = dir.path() / "witness";
    const std::string attack = "a`touch " + witness.string() + "`b 'quoted' \"double\" \\ @macro\nsecond line";
    Figure f = small_figure("quoting");
    f.title = f.x_label = f.y_label = attack;
    f.series[0].label = attack;
    f.labels.push_back({f.series[0].x[0], f.series[0].y[0], attack});
    const WrittenFigure w = write_figure(f, dir.path());
    BOOST_TEST(!fs::exists(witness));
    BOOST_TEST(fs::file_size(w.png) > 0u);
    // The text reaches the picture as written: the SVG holds the title's first line (XML-escaped quotes).
    std::ifstream svg(w.svg);
    const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    BOOST_TEST(has(text, "touch " + witness.string()));
}

BOOST_AUTO_TEST_SUITE_END()
