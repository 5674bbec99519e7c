// io::Table: one column list and one push per row give the CSV, the aligned text and the
// Markdown of a result table. The expected strings are the bytes the result files hold (a
// changed byte would change every shipped table), so they are compared exactly.
#define BOOST_TEST_MODULE tables
#include <boost/test/unit_test.hpp>

#include "io/table.h"

#include <cmath>

using namespace tribo::io;

namespace {
// A bulk charge in C (CSV: 6 significant digits in e-notation; text: sci with 3) beside its
// sample name and a count.
Table charges() {
    Table t;
    t.title = "Bulk charges";
    t.columns = {Column("sample", "sample"), Column("bulk_C", "bulk [C]", spec_format("{:.6e}"), sci_format(3)),
                 Column("particles", "n")};
    t.add({"PTFE", -1.234567e-9, 500});
    t.add({"PE", 2.5e-10, 12});
    return t;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(column_tables)

BOOST_AUTO_TEST_CASE(csv_names_carry_units_and_cells_are_written_verbatim) {
    Table t = charges();
    // CsvRows writes a cell as it is, without quotes: input::CsvTable splits on every comma,
    // so a text cell is the caller's to keep free of commas.
    t.add({"a b", 0.0, -3});
    t.comment = "two\nlines";
    BOOST_TEST(t.csv_rows().str() == "# two\n# lines\nsample,bulk_C,particles\nPTFE,-1.234567e-09,500\n"
                                     "PE,2.500000e-10,12\na b,0.000000e+00,-3\n");
}

BOOST_AUTO_TEST_CASE(text_is_right_aligned_under_the_headers) {
    // Widths: "sample" 6, "-1.235e-09" 10, "n"/"500" 3; two spaces between columns.
    BOOST_TEST(charges().text_table().str() == "sample    bulk [C]    n\n"
                                               "-----------------------\n"
                                               "  PTFE  -1.235e-09  500\n"
                                               "    PE   2.500e-10   12\n");
}

BOOST_AUTO_TEST_CASE(markdown_has_the_headers_and_right_aligned_columns) {
    const std::string md = markdown(charges());
    BOOST_TEST(md == "### Bulk charges\n\n| sample | bulk [C] | n |\n|---:|---:|---:|\n| PTFE | -1.235e-09 | 500 |\n"
                     "| PE | 2.500e-10 | 12 |\n\n");
}

BOOST_AUTO_TEST_CASE(a_column_in_one_output_only_and_a_text_only_row) {
    Table t;
    t.columns = {Column("radius_m", "r [mm]", spec_format("{:.6e}"), fixed_format(2)).scaled_in_text(1e3),
                 Column("radius_low_m", "").csv_only(), Column("", "range").text_only()};
    t.add({1.5e-3, 1.0e-3, "1..2"});
    t.add_text_row({"fit", "-", "ok"});
    BOOST_TEST(t.csv_rows().str() == "radius_m,radius_low_m\n1.500000e-03,0.001\n");
    const TextTable x = t.text_table();
    BOOST_TEST(x.header == (std::vector<std::string>{"r [mm]", "range"}));
    BOOST_TEST(x.rows.size() == 2u);
    BOOST_TEST(x.rows[0] == (std::vector<std::string>{"1.50", "1..2"}));  // m scaled to mm in text only
    BOOST_TEST(x.rows[1] == (std::vector<std::string>{"fit", "ok"}));
}

BOOST_AUTO_TEST_CASE(formats_of_missing_and_non_finite_numbers) {
    // sci/fixed write "nan" for any NaN (fmt would write "-nan" for a negative one); finite_or
    // writes its text for NaN and both infinities; an empty cell stays empty.
    BOOST_TEST(sci_format(2)(-std::nan("")) == "nan");
    BOOST_TEST(sci_format(2)(-std::nan("")) == sci(-std::nan(""), 2));
    BOOST_TEST(fixed_format(1)(2.25) == fixed(2.25, 1));
    BOOST_TEST(finite_or(spec_format("{:.9g}"), "")(INFINITY) == "");
    BOOST_TEST(finite_or(spec_format("{:.9g}"), "-")(std::nan("")) == "-");
    BOOST_TEST(finite_or(spec_format("{:.9g}"), "")(1.0 / 3.0) == "0.333333333");
    Table t;
    t.columns = {Column("kind", "kind"), Column("x_m", "x [m]", spec_format("{:.3e}"), sci_format(1))};
    t.columns.push_back(Column("inside", "inside"));
    t.add({differ("PW (aluminium)", "PW"), Cell(), yes_no(true)});
    BOOST_TEST(t.csv_header() == "kind,x_m,inside\n");
    BOOST_TEST(t.csv_line(t.rows[0].cells) == "PW,,1\n");
    BOOST_TEST(t.text_table().rows[0] == (std::vector<std::string>{"PW (aluminium)", "", "yes"}));
}

BOOST_AUTO_TEST_SUITE_END()
