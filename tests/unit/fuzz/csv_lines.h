#pragma once
// A CSV table of cases/ seen as lines ('#' comments, one header, no quoting), to mutate one
// cell, one row or one column while keeping the rest byte for byte.
#include <string>
#include <vector>

namespace tribo::fuzz {

struct CsvLines {
    std::vector<std::string> lines;
    std::size_t header_line = 0;
    std::vector<std::string> header;
    std::vector<std::size_t> row_lines;  // line index of each data row
    std::vector<std::vector<std::string>> rows;

    static CsvLines parse(const std::string& text);
    std::string text() const;
    // Copies with one cell replaced, one column dropped (header and every row), the data rows
    // removed (header and comments kept), one row doubled, or one row given an extra cell.
    std::string with_cell(std::size_t row, std::size_t column, const std::string& value) const;
    std::string without_column(std::size_t column) const;
    std::string header_only() const;
    std::string with_row_doubled(std::size_t row) const;
    std::string with_extra_cell(std::size_t row, const std::string& value) const;
    std::string with_header_cell(std::size_t column, const std::string& name) const;
    // Line number (1-based) of a data row, as the program counts it in messages.
    int line_number(std::size_t row) const { return static_cast<int>(row_lines[row]) + 1; }
};

std::vector<std::string> split_cells(const std::string& line);
std::string join_cells(const std::vector<std::string>& cells);

}  // namespace tribo::fuzz
