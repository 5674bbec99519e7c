#pragma once
// Provenance files (run.toml) written line by line, every string value through toml11's
// serializer (input/toml_access.h: toml_string), so that a command line or a name holding quotes,
// newlines or brackets reads back as itself and can never add keys or tables.
#include "input/toml_access.h"

#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <vector>

namespace tribo::input {

class TomlLines {
public:
    TomlLines& comment(const std::string& text) {
        text_ += "# ";
        for (const char c : text) text_ += c == '\n' ? std::string("\n# ") : std::string(1, c);
        text_ += "\n";
        return *this;
    }
    TomlLines& add(const std::string& key, const std::string& v) { return raw_line(key, toml_string(v)); }
    TomlLines& add(const std::string& key, const char* v) { return add(key, std::string(v)); }
    TomlLines& add(const std::string& key, bool v) { return raw_line(key, v ? "true" : "false"); }
    TomlLines& add(const std::string& key, long long v) { return raw_line(key, fmt::format("{}", v)); }
    TomlLines& add(const std::string& key, std::uint64_t v) { return raw_line(key, fmt::format("{}", v)); }
    TomlLines& add(const std::string& key, int v) { return add(key, static_cast<long long>(v)); }
    TomlLines& add(const std::string& key, long v) { return add(key, static_cast<long long>(v)); }
    // A float: shortest text that reads back exactly, or `digits` significant digits in e-notation.
    TomlLines& add(const std::string& key, double v, int digits = -1) {
        return raw_line(key, digits < 0 ? fmt::format("{}", v) : fmt::format("{:.{}e}", v, digits));
    }
    TomlLines& add(const std::string& key, const std::vector<std::string>& v) {
        std::string s = "[";
        for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + toml_string(v[k]);
        return raw_line(key, s + "]");
    }
    TomlLines& add(const std::string& key, const std::vector<double>& v) {
        std::string s = "[";
        for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + fmt::format("{}", v[k]);
        return raw_line(key, s + "]");
    }
    const std::string& str() const { return text_; }

private:
    TomlLines& raw_line(const std::string& key, const std::string& value) {
        text_ += key + " = " + value + "\n";
        return *this;
    }
    std::string text_;
};

}  // namespace tribo::input
