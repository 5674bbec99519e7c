#pragma once
// A small reader for the CSV tables of cases/ (comments start with '#', one header line, no
// quoting). Lookups by column name; bad numbers and missing columns are InputErrors naming the
// file, the line and the column.
#include <string>
#include <vector>

namespace tribo::cases {

class CsvTable {
public:
    static CsvTable load(const std::string& path);
    std::size_t rows() const { return rows_.size(); }
    const std::string& text(std::size_t row, const std::string& column) const;
    double number(std::size_t row, const std::string& column) const;
    bool has_column(const std::string& column) const;
    const std::string& path() const { return path_; }

private:
    std::size_t column_index(const std::string& column) const;
    std::string path_;
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
    std::vector<int> line_numbers_;
};

}  // namespace tribo::cases
