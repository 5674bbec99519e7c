#pragma once
// Tables of results: CSV rows with their units in the column names, aligned text and Markdown.

#include <cstdint>
#include <concepts>
#include <optional>
#include <string>
#include <vector>

namespace tribo::io {

// Rows to write as CSV: header of column names with units, rows of numbers or text, each cell
// written as it is (no quoting; the reader of CSV files is input::CsvTable).
struct CsvRows {
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
    std::string comment;  // written as leading '# ' lines
    std::string str() const;
};

// A fixed-width text table for the terminal and for Markdown reports.
struct TextTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::string str() const;       // aligned columns
    std::string markdown() const;  // | a | b |
};

// How a number is written: a fmt format of one double, and what is written instead for a NaN
// or for any value that is not finite (when set).
struct Format {
    std::string spec = "{}";
    std::optional<std::string> nan, nonfinite;
    std::string operator()(double v) const;
};
Format sci_format(int digits);    // as sci(): 1.2345e-05, "nan" for NaN
Format fixed_format(int digits);  // as fixed(): 12.345, "nan" for NaN
Format spec_format(std::string spec);  // fmt's own, e.g. "{:.6e}" (NaN as fmt writes it)
Format finite_or(Format f, std::string instead);  // `instead` for NaN and infinities

// One value of a cell: empty, a number written by its column's format, an integer, or text
// written as it is. (Plain members rather than a std::variant: GCC 12 warns falsely of an
// uninitialised string when a variant holding one is moved.)
struct Value {
    enum class Kind { empty, number, integer, text } kind = Kind::empty;
    double number = 0.0;
    std::int64_t integer = 0;
    std::string text;
};

// A cell: one value for both text and CSV, or a text value of its own (e.g. "PW (aluminium)" in
// text, "PW" in CSV).
struct Cell {
    Value csv;
    Value text;
    bool own_text = false;  // text holds the text value; else text and CSV show csv
    Cell() = default;
    Cell(double v) { csv.kind = Value::Kind::number, csv.number = v; }
    template <std::integral I>
        requires(!std::same_as<I, bool> && !std::same_as<I, char>)
    Cell(I v) {
        csv.kind = Value::Kind::integer, csv.integer = static_cast<std::int64_t>(v);
    }
    Cell(std::string v) { csv.kind = Value::Kind::text, csv.text = std::move(v); }
    Cell(const char* v) : Cell(std::string(v)) {}
};
Cell differ(Cell text, Cell csv);  // a cell written as `text` in text and Markdown, as `csv` in CSV
Cell yes_no(bool b);               // a flag: "yes" / "no" in text, 1 / 0 in CSV

// A column: its CSV name with the unit (e.g. "bulk_C"), its header in text and Markdown (e.g.
// "bulk [C]"), the formats of its numbers in each, and whether it is in both outputs.
enum class Shown { both, csv_only, text_only };
struct Column {
    std::string name;
    std::string header;
    Format csv_format;
    Format text_format;
    Shown shown = Shown::both;
    double text_scale = 1.0;  // a number is multiplied by it for text (e.g. 1e3: m in CSV, mm in text)

    Column(std::string name_, std::string header_, Format both = {})  // one format for CSV and text
        : name(std::move(name_)), header(std::move(header_)), csv_format(both), text_format(std::move(both)) {}
    Column(std::string name_, std::string header_, Format csv, Format text)
        : name(std::move(name_)), header(std::move(header_)), csv_format(std::move(csv)), text_format(std::move(text)) {}
    Column& csv_only() { return shown = Shown::csv_only, *this; }
    Column& text_only() { return shown = Shown::text_only, *this; }
    Column& scaled_in_text(double s) { return text_scale = s, *this; }
};

// A column of a file written only as CSV: its name is its header.
inline Column csv_column(std::string name, Format f = {}) { return Column(name, name, std::move(f)); }

// A row: one cell per column (cells of columns an output does not show are skipped there);
// a text-only row (e.g. fitted orders under a convergence table) is not written to CSV.
struct Row {
    std::vector<Cell> cells;
    bool text_only = false;
};

// A titled table: columns declared once, rows pushed once, written as CSV, aligned text and
// Markdown, with findings printed under it.
struct Table {
    std::string title;
    std::vector<Column> columns;
    std::vector<Row> rows;
    std::vector<std::string> notes;
    std::string comment;  // the CSV's leading '# ' lines

    void add(std::vector<Cell> cells) { rows.push_back({std::move(cells), false}); }
    void add_text_row(std::vector<Cell> cells) { rows.push_back({std::move(cells), true}); }
    CsvRows csv_rows() const;
    TextTable text_table() const;
    std::string csv_header() const;                          // column names and a newline
    std::string csv_line(const std::vector<Cell>& cells) const;  // one row and a newline
};
std::string print(const Table& t);     // title, aligned table, notes
std::string markdown(const Table& t);  // ### title, Markdown table, notes

std::string sci(double v, int digits = 4);  // 1.2345e-05
std::string fixed(double v, int digits = 3);

}  // namespace tribo::io
