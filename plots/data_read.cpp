// read_script_data and read_csv_data: the numbers a figure's script and CSV hold (validate.h).
#include "plots/validate.h"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fs = std::filesystem;

namespace tribo::plots {

namespace {

[[noreturn]] void bad(const fs::path& path, std::size_t line, const std::string& what) {
    throw std::runtime_error(fmt::format("{}:{}: {}", path.string(), line, what));
}

std::ifstream open(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", path.string()));
    return in;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

// A whole token as a double, in the C locale's syntax (NaN accepted), or the reason it is not.
double to_number(std::string_view token, const fs::path& path, std::size_t line) {
    token = trim(token);
    double v = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || end != token.data() + token.size() || token.empty())
        bad(path, line, fmt::format("'{}' is not a number", token));
    return v;
}

// The datablock's terminator if `line` opens one ("$name << EOD"), else empty.
std::string datablock_end(std::string_view line) {
    line = trim(line);
    const auto at = line.find("<<");
    if (line.empty() || line.front() != '$' || at == std::string_view::npos) return "";
    return std::string(trim(line.substr(at + 2)));
}

}  // namespace

std::vector<std::vector<double>> read_script_data(const fs::path& path) {
    std::ifstream in = open(path);
    std::vector<std::vector<double>> rows;
    std::string line, end;
    for (std::size_t n = 1; std::getline(in, line); ++n) {
        if (end.empty()) {
            end = datablock_end(line);
            continue;
        }
        const std::string_view t = trim(line);
        if (t == end) {
            end.clear();
            continue;
        }
        if (t.empty() || t.front() == '#') continue;
        std::vector<double> row;
        for (std::size_t b = 0; b < t.size();) {
            const std::size_t e = std::min(t.find_first_of(" \t", b), t.size());
            if (e > b) row.push_back(to_number(t.substr(b, e - b), path, n));
            b = e + 1;
        }
        if (row.size() != 4) bad(path, n, fmt::format("{} numbers where x y y_low y_high are expected", row.size()));
        rows.push_back(std::move(row));
    }
    if (!end.empty()) throw std::runtime_error(fmt::format("{}: a datablock is not closed by {}", path.string(), end));
    return rows;
}

std::vector<std::vector<double>> read_csv_data(const fs::path& path) {
    std::ifstream in = open(path);
    std::vector<std::vector<double>> rows;
    std::string line;
    bool header = false;
    for (std::size_t n = 1; std::getline(in, line); ++n) {
        const std::string_view t = trim(line);
        if (t.empty() || t.front() == '#') continue;
        if (!header) {
            if (t != "series,x,y,y_low,y_high") bad(path, n, "the header is not series,x,y,y_low,y_high");
            header = true;
            continue;
        }
        std::size_t pos = 0;  // past the series field: quoted ("" is a quote) or plain
        if (t.front() == '"') {
            for (pos = 1;; ++pos) {
                if (pos >= t.size()) bad(path, n, "the series name's quote is not closed");
                if (t[pos] != '"') continue;
                if (pos + 1 < t.size() && t[pos + 1] == '"') ++pos;  // "" inside: a quote character
                else break;
            }
            ++pos;
        } else {
            pos = t.find(',');
        }
        if (pos >= t.size() || t[pos] != ',') bad(path, n, "no comma after the series name");
        std::vector<double> row;
        for (std::size_t b = pos + 1;;) {
            const std::size_t e = std::min(t.find(',', b), t.size());
            row.push_back(to_number(t.substr(b, e - b), path, n));
            if (e == t.size()) break;
            b = e + 1;
        }
        if (row.size() != 4) bad(path, n, fmt::format("{} numbers where x,y,y_low,y_high are expected", row.size()));
        rows.push_back(std::move(row));
    }
    if (!header) throw std::runtime_error(fmt::format("{}: no header line series,x,y,y_low,y_high", path.string()));
    return rows;
}

}  // namespace tribo::plots
