#include "csv_lines.h"

#include <sstream>

namespace tribo::fuzz {

std::vector<std::string> split_cells(const std::string& line) {
    std::vector<std::string> cells(1);
    for (char ch : line) {
        if (ch == ',') cells.emplace_back();
        else cells.back() += ch;
    }
    return cells;
}

std::string join_cells(const std::vector<std::string>& cells) {
    std::string s;
    for (std::size_t k = 0; k < cells.size(); ++k) s += (k ? "," : "") + cells[k];
    return s;
}

CsvLines CsvLines::parse(const std::string& text) {
    CsvLines t;
    std::istringstream in(text);
    std::string line;
    bool have_header = false;
    while (std::getline(in, line)) {
        const std::size_t i = t.lines.size();
        t.lines.push_back(line);
        if (line.empty() || line[0] == '#') continue;
        if (!have_header) {
            have_header = true;
            t.header_line = i;
            t.header = split_cells(line);
        } else {
            t.row_lines.push_back(i);
            t.rows.push_back(split_cells(line));
        }
    }
    return t;
}

std::string CsvLines::text() const {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

std::string CsvLines::with_cell(std::size_t row, std::size_t column, const std::string& value) const {
    CsvLines c = *this;
    std::vector<std::string> cells = rows[row];
    cells[column] = value;
    c.lines[row_lines[row]] = join_cells(cells);
    return c.text();
}

std::string CsvLines::without_column(std::size_t column) const {
    CsvLines c = *this;
    auto drop = [column](std::vector<std::string> cells) {
        cells.erase(cells.begin() + static_cast<long>(column));
        return join_cells(cells);
    };
    c.lines[header_line] = drop(header);
    for (std::size_t r = 0; r < rows.size(); ++r) c.lines[row_lines[r]] = drop(rows[r]);
    return c.text();
}

std::string CsvLines::header_only() const {
    std::string s;
    for (std::size_t i = 0; i <= header_line; ++i) s += lines[i] + "\n";
    return s;
}

std::string CsvLines::with_row_doubled(std::size_t row) const {
    CsvLines c = *this;
    c.lines.insert(c.lines.begin() + static_cast<long>(row_lines[row]), lines[row_lines[row]]);
    return c.text();
}

std::string CsvLines::with_extra_cell(std::size_t row, const std::string& value) const {
    CsvLines c = *this;
    c.lines[row_lines[row]] += "," + value;
    return c.text();
}

std::string CsvLines::with_header_cell(std::size_t column, const std::string& name) const {
    CsvLines c = *this;
    std::vector<std::string> cells = header;
    cells[column] = name;
    c.lines[header_line] = join_cells(cells);
    return c.text();
}

}  // namespace tribo::fuzz
