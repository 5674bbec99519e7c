#include "plots/text.h"

#include <fmt/format.h>

#include <cmath>

namespace tribo::plots::detail {

std::string number(double v) { return std::isnan(v) ? "NaN" : fmt::format("{}", v); }

std::string gnuplot_string(const std::string& s) {
    std::string out = "'";
    for (const char c : s) {
        if (c == '\'') {
            out += "''";
        } else if (c == '\n') {
            out += "'.\"\\n\".'";
        } else if (static_cast<unsigned char>(c) < 0x20) {
            out += ' ';
        } else {
            out += c;
        }
    }
    return out + "'";
}

std::string one_line(const std::string& s) {
    std::string out;
    for (const char c : s) out += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
    return out;
}

std::string csv_field(const std::string& s) {
    std::string out = "\"";
    for (const char c : one_line(s)) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace tribo::plots::detail
