#include "input/csv_table.h"

#include "input/number_parse.h"
#include "io/input_file.h"
#include "io/interrupt.h"
#include "model/input_error.h"

#include <cmath>

namespace tribo::input {

bool Range::contains(double x) const {
    if (lo_open ? !(x > lo) : !(x >= lo)) return false;
    if (hi_open ? !(x < hi) : !(x <= hi)) return false;
    return !whole || x == std::floor(x);
}

namespace {
// The cells of one line, split at every comma (so "a," has two cells) and trimmed.
std::vector<std::string> split_cells(std::string_view line) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        cells.emplace_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return cells;
}

bool prefix_rule(const ColumnRule& r) { return !r.column.empty() && r.column.back() == '*'; }
bool matches(const ColumnRule& r, const std::string& column) {
    return prefix_rule(r) ? column.compare(0, r.column.size() - 1, r.column, 0, r.column.size() - 1) == 0 : column == r.column;
}
}  // namespace

CsvTable CsvTable::load(const std::string& path, const std::string& origin, std::uintmax_t max_bytes) {
    return parse(io::read_input_file(path, max_bytes ? max_bytes : io::max_csv_bytes, "CSV", origin), path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& source) {
    CsvTable t;
    t.path_ = source;
    std::string_view rest(text);
    if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);  // UTF-8 byte order mark (spreadsheet exports)
    int line_no = 0;
    while (!rest.empty()) {
        const std::size_t nl = rest.find('\n');
        std::string_view line = rest.substr(0, nl);
        rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
        // A 64 MiB table takes a second or two to split: a signal stops it within 2^16 lines.
        if ((++line_no & 0xffff) == 0) io::throw_if_interrupted("interrupted while reading " + source);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF
        const std::string_view content = trim(line);
        if (content.empty() || content[0] == '#') continue;
        const std::string where = "line " + std::to_string(line_no);
        if (content.find('\r') != std::string_view::npos)
            throw InputError(source, where, std::string(content.substr(0, 40)), "holds a carriage return inside the line");
        std::vector<std::string> cells = split_cells(line);
        for (const std::string& c : cells)
            if (!c.empty() && c[0] == '"')
                throw InputError(source, where, c, "quoted cells are not supported (no commas inside a cell)");
        if (t.header_.empty()) {
            for (std::size_t i = 0; i < cells.size(); ++i) {
                if (cells[i].empty()) throw InputError(source, where + " (header)", std::string(content), "has an empty column name");
                if (!t.column_of_.emplace(cells[i], i).second)
                    throw InputError(source, where + " (header), " + cells[i], cells[i], "names this column twice");
            }
            t.header_ = std::move(cells);
            continue;
        }
        if (cells.size() != t.header_.size())
            throw InputError(source, where, std::string(content),
                             "has " + std::to_string(cells.size()) + " cells, the header has " + std::to_string(t.header_.size()));
        t.rows_.push_back(std::move(cells));
        t.line_numbers_.push_back(line_no);
    }
    if (t.header_.empty()) throw InputError(source, "(header)", "", "the file has no header line");
    return t;
}

bool CsvTable::has_column(const std::string& column) const { return column_of_.count(column) != 0; }

std::size_t CsvTable::column_index(const std::string& column) const {
    const auto it = column_of_.find(column);
    if (it == column_of_.end()) throw InputError(path_, "column " + column, "", "missing from the header");
    return it->second;
}

std::string CsvTable::key(std::size_t row, const std::string& column) const {
    return "row " + std::to_string(row + 1) + " (line " + std::to_string(line_numbers_.at(row)) + "), " + column;
}

void CsvTable::fail(std::size_t row, const std::string& column, const std::string& problem) const {
    throw InputError(path_, key(row, column), text(row, column), problem);
}

const std::string& CsvTable::text(std::size_t row, const std::string& column) const {
    return rows_.at(row)[column_index(column)];
}

double CsvTable::number(std::size_t row, const std::string& column, const Range& r) const {
    const double x = finite_number(text(row, column), path_, key(row, column));
    if (!r.contains(x)) fail(row, column, r.problem);
    return x;
}

std::optional<double> CsvTable::optional_number(std::size_t row, const std::string& column, const Range& r) const {
    if (empty(row, column)) return std::nullopt;
    return number(row, column, r);
}

std::int64_t CsvTable::count(std::size_t row, const std::string& column) const {
    return static_cast<std::int64_t>(number(row, column, range::count));
}

void CsvTable::check(const std::vector<ColumnRule>& rules) const {
    for (const ColumnRule& rule : rules)
        if (rule.required && !prefix_rule(rule)) column_index(rule.column);
    for (const std::string& column : header_)
        for (const ColumnRule& rule : rules) {
            if (!matches(rule, column)) continue;
            for (std::size_t k = 0; k < rows(); ++k) {
                if ((k & 0xffff) == 0xffff) io::throw_if_interrupted("interrupted while checking " + path_);
                if (rule.is_text) {
                    if (!rule.may_be_empty && empty(k, column)) fail(k, column, "is empty");
                } else if (rule.may_be_empty) {
                    optional_number(k, column, rule.range);
                } else {
                    number(k, column, rule.range);
                }
            }
            break;  // the first rule that names a column is its rule
        }
}

void CsvTable::require_rows(const std::string& what) const {
    if (rows_.empty()) throw InputError(path_, "(rows)", "", "holds no data rows (" + what + ")");
}

}  // namespace tribo::input
