#pragma once
// The one reader for the CSV files tribo reads (the DEM's particles.csv, contact_stats.csv,
// dA_distribution.csv and summary.csv, the charging parameter tables, the paper's tables):
// '#' starts a comment line, one header line, no quoting; a UTF-8 byte order mark and CRLF line
// ends are stripped, spaces and tabs around a cell are trimmed. Lookups by column name.
//
// Every refusal is an InputError with source = the file, key = "row R (line L), COLUMN" (R counts
// the data rows from 1, L the file's lines), value = the cell's text and the problem. Numbers go
// through input::parse_number (strict: whole cell, no hex) and must be finite: "nan" and "inf" are
// never numbers here. A missing value is an empty cell (what our writers write for it), read with
// optional_number; a reader that knows of another spelling (contact_stats.csv's t_hi = inf) tests
// the text itself.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace tribo::input {

// The physical range a column's numbers must lie in (always finite as well).
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false, hi_open = false;
    bool whole = false;        // a whole number
    const char* problem = "";  // what is said when a number falls outside, e.g. "must be >= 0"
    bool contains(double x) const;
};

namespace range {
inline constexpr Range finite{};
inline constexpr Range non_negative{0.0, std::numeric_limits<double>::infinity(), false, false, false, "must be >= 0"};
inline constexpr Range positive{0.0, std::numeric_limits<double>::infinity(), true, false, false, "must be > 0"};
inline constexpr Range count{0.0, 9.007199254740992e15, false, false, true, "must be a whole number >= 0"};
inline constexpr Range unit_interval{0.0, 1.0, false, false, false, "must lie in [0, 1]"};
// No particle of a charger holds more than its air-breakdown charge, 4 pi eps0 r^2 E_b: 3.3e-8 C
// at r = 10 mm; 1e-6 C in magnitude is far above that.
inline constexpr Range particle_charge{-1e-6, 1e-6, false, false, false, "must lie in [-1e-6, 1e-6] C"};
}  // namespace range

// A rule for the cells of one column (or, with a name ending in '*', of every column whose name
// starts with what comes before it): a text column's cells must not be empty; a number column's
// must be finite numbers within `range`, or empty where that is allowed. A named column must be in
// the header if `required`; a prefix rule never requires one.
struct ColumnRule {
    std::string column;
    bool is_text = false;
    Range range = range::finite;
    bool may_be_empty = false;
    bool required = true;
};
inline ColumnRule text_column(std::string name) { return {std::move(name), true}; }
inline ColumnRule number_column(std::string name, Range r, bool may_be_empty = false, bool required = true) {
    return {std::move(name), false, r, may_be_empty, required};
}

class CsvTable {
public:
    // Reads (io::read_input_file: a regular file of at most `max_bytes`, default io::max_csv_bytes)
    // and splits the file; the header must exist, name every column once, and every row must have
    // as many cells as the header. `origin` says where the path came from (an option or a case key).
    static CsvTable load(const std::string& path, const std::string& origin = "", std::uintmax_t max_bytes = 0);
    // The same from text in memory; `source` names it in errors.
    static CsvTable parse(const std::string& text, const std::string& source);

    std::size_t rows() const { return rows_.size(); }
    bool has_column(const std::string& column) const;
    const std::vector<std::string>& columns() const { return header_; }
    const std::string& path() const { return path_; }

    // The trimmed cell; a column missing from the header is an InputError.
    const std::string& text(std::size_t row, const std::string& column) const;
    bool empty(std::size_t row, const std::string& column) const { return text(row, column).empty(); }
    // A finite number within `r`.
    double number(std::size_t row, const std::string& column, const Range& r = range::finite) const;
    // nullopt for an empty cell, else as number().
    std::optional<double> optional_number(std::size_t row, const std::string& column, const Range& r = range::finite) const;
    // A whole number >= 0.
    std::int64_t count(std::size_t row, const std::string& column) const;

    // Checks every cell of the columns the rules name; the file's format in one place.
    void check(const std::vector<ColumnRule>& rules) const;
    // At least one data row, else InputError(path, "(rows)", "", "holds no data rows: " + what).
    void require_rows(const std::string& what) const;

    // The key of a cell in errors, "row R (line L), COLUMN".
    std::string key(std::size_t row, const std::string& column) const;
    // An InputError for that cell.
    [[noreturn]] void fail(std::size_t row, const std::string& column, const std::string& problem) const;

private:
    std::size_t column_index(const std::string& column) const;
    std::string path_;
    std::vector<std::string> header_;
    std::unordered_map<std::string, std::size_t> column_of_;  // header_ by name: lookups in O(1), not O(columns)
    std::vector<std::vector<std::string>> rows_;
    std::vector<int> line_numbers_;
};

}  // namespace tribo::input
