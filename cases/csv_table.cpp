#include "cases/csv_table.h"

#include "cases/input_error.h"

#include <fstream>
#include <sstream>

namespace tribo::cases {

CsvTable CsvTable::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "(file)", path, "cannot be opened for reading");
    CsvTable t;
    t.path_ = path;
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.emplace_back();
        if (t.header_.empty()) {
            t.header_ = cells;
            continue;
        }
        if (cells.size() != t.header_.size())
            throw InputError(path, "line " + std::to_string(line_no), line,
                             "has " + std::to_string(cells.size()) + " cells, the header has " +
                                 std::to_string(t.header_.size()));
        t.rows_.push_back(cells);
        t.line_numbers_.push_back(line_no);
    }
    if (t.header_.empty()) throw InputError(path, "(header)", "", "the file has no header line");
    return t;
}

bool CsvTable::has_column(const std::string& column) const {
    for (const auto& h : header_)
        if (h == column) return true;
    return false;
}

std::size_t CsvTable::column_index(const std::string& column) const {
    for (std::size_t i = 0; i < header_.size(); ++i)
        if (header_[i] == column) return i;
    throw InputError(path_, "column " + column, "", "missing from the header");
}

const std::string& CsvTable::text(std::size_t row, const std::string& column) const {
    return rows_.at(row)[column_index(column)];
}

double CsvTable::number(std::size_t row, const std::string& column) const {
    const std::string& v = text(row, column);
    std::size_t used = 0;
    double x = 0.0;
    try {
        x = std::stod(v, &used);
    } catch (...) {
        used = 0;
    }
    if (used == 0 || used != v.size())
        throw InputError(path_, "line " + std::to_string(line_numbers_[row]) + " column " + column, v, "is not a number");
    return x;
}

}  // namespace tribo::cases
