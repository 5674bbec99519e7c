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

std::string print(const Table& t) {
    std::string s = t.title + "\n" + t.text.str();
    for (const auto& n : t.notes) s += "  " + n + "\n";
    return s;
}

std::string markdown(const Table& t) {
    std::string s = "### " + t.title + "\n\n" + t.text.markdown() + "\n";
    for (const auto& n : t.notes) s += n + "\n\n";
    return s;
}

std::string sci(double v, int digits) { return std::isnan(v) ? "nan" : fmt::format("{:.{}e}", v, digits); }
std::string fixed(double v, int digits) { return std::isnan(v) ? "nan" : fmt::format("{:.{}f}", v, digits); }

}  // namespace tribo::io
