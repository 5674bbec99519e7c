#include "input/toml_access.h"

#include "input/toml_shape.h"
#include "io/input_file.h"
#include "io/interrupt.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <sstream>

namespace tribo::input {

std::string join_key(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
}

namespace {

// Bounds on a TOML input's structure (toml_shape.h), checked before toml11 sees it. The shipped
// inputs and results (cases/, 255 files) reach depth 4, arrays of 28 elements, 266 values and 33
// tables; each bound is 15 to 40 times that. toml11 3.7's time grows faster than linearly in each
// (measured on a loaded 2-core machine: arrays of 10^4 elements 1.3 s, 4 * 10^4 15 s; 10^4 keys
// 0.8 s, 10^5 11 s; 10^4 tables 1.7 s), and at these bounds it stays under 0.2 s:
// toml11 recurses per level of nesting (a dotted part, an array, an inline table); 64 is far below
// the depth that overflows its stack (5000 dotted parts took 359 s of CPU).
constexpr std::size_t max_toml_nesting = 64;
constexpr std::size_t max_toml_array = 1024;
constexpr std::size_t max_toml_values = 4096;  // keys plus array elements
constexpr std::size_t max_toml_tables = 1024;

void check_shape(const std::string& path, const std::string& text) {
    const TomlShape s = toml_shape(text);
    if (s.deepest > max_toml_nesting)
        throw InputError(path, fmt::format("line {}", s.deepest_line), fmt::format("{} levels", s.deepest),
                         fmt::format("nests tables, dotted keys, arrays or inline tables deeper than {} levels: not a tribo input",
                                     max_toml_nesting));
    if (s.longest_array > max_toml_array)
        throw InputError(path, fmt::format("line {}", s.longest_array_line), fmt::format("an array of {} elements", s.longest_array),
                         fmt::format("arrays of a tribo input hold at most {} elements", max_toml_array));
    if (s.tables > max_toml_tables)
        throw InputError(path, "(tables)", fmt::format("{} tables", s.tables),
                         fmt::format("a tribo input holds at most {} [table] or [[array]] headers", max_toml_tables));
    if (s.values > max_toml_values)
        throw InputError(path, "(values)", fmt::format("{} keys and array elements", s.values),
                         fmt::format("a tribo input holds at most {}", max_toml_values));
}

}  // namespace

TomlDocument parse_toml_file(const std::string& path, const std::string& origin) {
    std::string text = io::read_input_file(path, io::max_toml_bytes, "TOML", origin);
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // a UTF-8 byte-order mark is not content
    check_shape(path, text);
    try {
        std::istringstream stream(text);
        return TomlDocument{path, toml::parse(stream, path)};
    } catch (const toml::syntax_error& e) {
        throw InputError(path, "(syntax)", "", std::string("is not valid TOML:\n") + e.what());
    } catch (const std::exception& e) {
        throw InputError(path, "(syntax)", "", std::string("cannot be read as TOML: ") + e.what());
    }
}

std::string toml_string(const std::string& s) { return toml::format(toml::value(s)); }

std::string toml_text(const toml::value& v) {
    if (v.is_string()) return v.as_string().str;
    std::ostringstream s;
    s << v;
    std::string text = s.str();
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
}

bool has_key(const toml::value& t, const std::string& key) { return t.is_table() && t.contains(key); }

bool integer_literal_fits(const toml::value& v) {
    if (!v.is_integer()) return false;
    const auto loc = v.location();
    const std::string line = loc.line_str();
    if (loc.column() < 1 || loc.column() - 1 + loc.region() > line.size()) return true;  // not from a file: toml11's own value
    std::string lit;
    for (const char c : line.substr(loc.column() - 1, loc.region()))
        if (c != '_') lit += c;
    bool negative = false;
    if (!lit.empty() && (lit[0] == '+' || lit[0] == '-')) {
        negative = lit[0] == '-';
        lit.erase(0, 1);
    }
    int base = 10;
    if (lit.size() > 2 && lit[0] == '0' && (lit[1] == 'x' || lit[1] == 'o' || lit[1] == 'b')) {
        base = lit[1] == 'x' ? 16 : lit[1] == 'o' ? 8 : 2;
        lit.erase(0, 2);
    }
    if (negative) lit.insert(0, "-");
    std::int64_t n = 0;
    const auto [end, ec] = std::from_chars(lit.data(), lit.data() + lit.size(), n, base);
    return ec == std::errc() && end == lit.data() + lit.size();
}

double require_number(const TomlDocument& doc, const toml::value& t, const std::string& where, const std::string& key) {
    if (!has_key(t, key)) throw InputError(doc.path, join_key(where, key), "", "missing (a number is required)");
    const toml::value& v = t.at(key);
    if (v.is_floating()) return v.as_floating();
    if (v.is_integer()) return static_cast<double>(v.as_integer());
    throw InputError(doc.path, join_key(where, key), toml_text(v), "is not a number");
}

std::string require_string(const TomlDocument& doc, const toml::value& t, const std::string& where,
                           const std::string& key) {
    if (!has_key(t, key)) throw InputError(doc.path, join_key(where, key), "", "missing (a string is required)");
    const toml::value& v = t.at(key);
    if (!v.is_string()) throw InputError(doc.path, join_key(where, key), toml_text(v), "is not a string");
    return v.as_string().str;
}

const toml::value& require_table(const TomlDocument& doc, const toml::value& t, const std::string& where,
                                 const std::string& key) {
    if (!has_key(t, key)) throw InputError(doc.path, join_key(where, key), "", "missing (a table is required)");
    const toml::value& v = t.at(key);
    if (!v.is_table()) throw InputError(doc.path, join_key(where, key), toml_text(v), "is not a table");
    return v;
}

std::vector<std::string> sorted_keys(const toml::value& t) {
    std::vector<std::string> keys;
    if (!t.is_table()) return keys;
    for (const auto& [k, v] : t.as_table()) keys.push_back(k);
    std::sort(keys.begin(), keys.end());
    return keys;
}

void reject_unknown_keys(const TomlDocument& doc, const toml::value& t, const std::string& where,
                         const std::set<std::string>& allowed) {
    for (const std::string& k : sorted_keys(t)) {
        if (allowed.count(k) == 0) {
            std::string list;
            for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
            throw InputError(doc.path, join_key(where, k), toml_text(t.at(k)), "unknown key (expected one of: " + list + ")");
        }
    }
}

}  // namespace tribo::input
