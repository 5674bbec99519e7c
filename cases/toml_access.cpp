#include "cases/toml_access.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <sstream>

namespace tribo::cases {

std::string join_key(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
}

namespace {

// Limits checked before parsing, so that no input can exhaust memory or the parser's stack:
// a case or materials file is a few kB; 16 MiB is far above any real one.
constexpr std::uintmax_t max_toml_bytes = 16u << 20;
// toml11 parses nested arrays and inline tables recursively; 64 levels is far above any real file
// (ours use 2) and far below the depth that overflows the stack.
constexpr int max_toml_nesting = 64;

// Deepest nesting of [ ] and { } outside strings and comments (table headers count 1 or 2).
int toml_nesting(const std::string& text) {
    int depth = 0, deepest = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '#') {
            while (i < text.size() && text[i] != '\n') ++i;
        } else if (c == '"' || c == '\'') {
            const bool triple = text.compare(i, 3, std::string(3, c)) == 0;
            const std::string close = triple ? std::string(3, c) : std::string(1, c);
            i += close.size();
            while (i < text.size() && text.compare(i, close.size(), close) != 0) {
                if (c == '"' && text[i] == '\\') ++i;  // an escape in a basic string
                if (!triple && text[i] == '\n') break;  // an unterminated one-line string: the parser says so
                ++i;
            }
            i += close.size() - 1;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

}  // namespace

TomlDocument parse_toml_file(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) throw InputError(path, "(file)", path, "does not exist");
    if (fs::is_directory(st)) throw InputError(path, "(file)", path, "is a folder, not a TOML file");
    if (!fs::is_regular_file(st)) throw InputError(path, "(file)", path, "is not a regular file (a device or a pipe?)");
    const std::uintmax_t bytes = fs::file_size(path, ec);
    if (ec || bytes > max_toml_bytes)
        throw InputError(path, "(file)", path, fmt::format("is {} bytes; a TOML input may hold at most {}", bytes, max_toml_bytes));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "(file)", path, "cannot be opened for reading");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // a UTF-8 byte-order mark is not content
    const int nesting = toml_nesting(text);
    if (nesting > max_toml_nesting)
        throw InputError(path, "(syntax)", fmt::format("{} levels of [ ] or {{ }}", nesting),
                         fmt::format("nests deeper than {} levels: not a tribo input", max_toml_nesting));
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

}  // namespace tribo::cases
