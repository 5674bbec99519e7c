#include "io/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tribo::io {

std::string CsvRows::str() const {
    std::string s;
    std::string c = comment;
    while (!c.empty()) {
        const auto nl = c.find('\n');
        s += "# " + c.substr(0, nl) + "\n";
        c = nl == std::string::npos ? "" : c.substr(nl + 1);
    }
    for (std::size_t i = 0; i < columns.size(); ++i) s += (i ? "," : "") + columns[i];
    s += "\n";
    for (const auto& row : rows) {
        for (std::size_t i = 0; i < row.size(); ++i) s += (i ? "," : "") + row[i];
        s += "\n";
    }
    return s;
}

namespace {
std::vector<std::size_t> widths(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::size_t> w(header.size(), 0);
    for (std::size_t i = 0; i < header.size(); ++i) w[i] = header[i].size();
    for (const auto& r : rows)
        for (std::size_t i = 0; i < r.size() && i < w.size(); ++i) w[i] = std::max(w[i], r[i].size());
    return w;
}
}  // namespace

std::string TextTable::str() const {
    const auto w = widths(header, rows);
    auto line = [&](const std::vector<std::string>& cells) {
        std::string s;
        for (std::size_t i = 0; i < w.size(); ++i)
            s += fmt::format("{:>{}}", i < cells.size() ? cells[i] : "", w[i]) + (i + 1 < w.size() ? "  " : "");
        return s + "\n";
    };
    std::string s = line(header);
    std::size_t total = 0;
    for (auto x : w) total += x + 2;
    s += std::string(total > 2 ? total - 2 : 0, '-') + "\n";
    for (const auto& r : rows) s += line(r);
    return s;
}

std::string TextTable::markdown() const {
    std::string s = "|";
    for (const auto& h : header) s += " " + h + " |";
    s += "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) s += "---:|";
    s += "\n";
    for (const auto& r : rows) {
        s += "|";
        for (const auto& c : r) s += " " + c + " |";
        s += "\n";
    }
    return s;
}

Format sci_format(int digits) { return {fmt::format("{{:.{}e}}", digits), "nan", std::nullopt}; }
Format fixed_format(int digits) { return {fmt::format("{{:.{}f}}", digits), "nan", std::nullopt}; }
Format spec_format(std::string spec) { return {std::move(spec), std::nullopt, std::nullopt}; }
Format finite_or(Format f, std::string instead) {
    f.nonfinite = std::move(instead);
    return f;
}

std::string Format::operator()(double v) const {
    if (nonfinite && !std::isfinite(v)) return *nonfinite;
    if (nan && std::isnan(v)) return *nan;
    return fmt::format(fmt::runtime(spec), v);
}

Cell differ(Cell text, Cell csv) {
    csv.text = std::move(text.csv);
    csv.own_text = true;
    return csv;
}

Cell yes_no(bool b) { return differ(b ? "yes" : "no", b ? "1" : "0"); }

namespace {
bool in_csv(const Column& c) { return c.shown != Shown::text_only; }
bool in_text(const Column& c) { return c.shown != Shown::csv_only; }

std::string written(const Value& v, const Format& f, double scale) {
    switch (v.kind) {
        case Value::Kind::number: return f(v.number * scale);
        case Value::Kind::integer: return fmt::format("{}", v.integer);
        case Value::Kind::text: return v.text;
        case Value::Kind::empty: break;
    }
    return "";
}

std::vector<std::string> csv_cells(const std::vector<Column>& columns, const std::vector<Cell>& cells) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < columns.size() && i < cells.size(); ++i)
        if (in_csv(columns[i])) out.push_back(written(cells[i].csv, columns[i].csv_format, 1.0));
    return out;
}
}  // namespace

CsvRows Table::csv_rows() const {
    CsvRows c;
    c.comment = comment;
    for (const Column& col : columns)
        if (in_csv(col)) c.columns.push_back(col.name);
    for (const Row& r : rows)
        if (!r.text_only) c.rows.push_back(csv_cells(columns, r.cells));
    return c;
}

TextTable Table::text_table() const {
    TextTable t;
    for (const Column& col : columns)
        if (in_text(col)) t.header.push_back(col.header);
    for (const Row& r : rows) {
        std::vector<std::string> cells;
        for (std::size_t i = 0; i < columns.size() && i < r.cells.size(); ++i) {
            if (!in_text(columns[i])) continue;
            const Cell& c = r.cells[i];
            cells.push_back(c.own_text ? written(c.text, columns[i].text_format, 1.0)
                                       : written(c.csv, columns[i].text_format, columns[i].text_scale));
        }
        t.rows.push_back(std::move(cells));
    }
    return t;
}

std::string Table::csv_header() const {
    CsvRows c;
    for (const Column& col : columns)
        if (in_csv(col)) c.columns.push_back(col.name);
    return c.str();
}

std::string Table::csv_line(const std::vector<Cell>& cells) const {
    std::string s;
    bool first = true;
    for (const std::string& x : csv_cells(columns, cells)) s += (first ? "" : ",") + x, first = false;
    return s + "\n";
}

std::string print(const Table& t) {
    std::string s = t.title + "\n" + t.text_table().str();
    for (const auto& n : t.notes) s += "  " + n + "\n";
    return s;
}

std::string markdown(const Table& t) {
    std::string s = "### " + t.title + "\n\n" + t.text_table().markdown() + "\n";
    for (const auto& n : t.notes) s += n + "\n\n";
    return s;
}

std::string sci(double v, int digits) { return std::isnan(v) ? "nan" : fmt::format("{:.{}e}", v, digits); }
std::string fixed(double v, int digits) { return std::isnan(v) ? "nan" : fmt::format("{:.{}f}", v, digits); }

}  // namespace tribo::io
