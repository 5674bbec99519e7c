#include "toml_lines.h"

#include <map>
#include <sstream>

namespace tribo::fuzz {

namespace {
std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}
// The value without a trailing comment; the files of cases/ have no '#' inside strings.
std::string strip_comment(const std::string& v) {
    const auto h = v.find('#');
    return trim(h == std::string::npos ? v : v.substr(0, h));
}
TomlKind kind_of(const std::string& v) {
    if (!v.empty() && v[0] == '"') return TomlKind::string;
    if (v == "true" || v == "false") return TomlKind::boolean;
    if (!v.empty() && v[0] == '[') return TomlKind::array;
    return TomlKind::number;
}
}  // namespace

TomlLines TomlLines::parse(const std::string& text) {
    TomlLines t;
    std::istringstream in(text);
    std::string line, table;
    std::map<std::string, int> array_count;
    while (std::getline(in, line)) t.lines.push_back(line);
    for (std::size_t i = 0; i < t.lines.size(); ++i) {
        const std::string s = trim(t.lines[i]);
        if (s.empty() || s[0] == '#') continue;
        if (s.rfind("[[", 0) == 0) {
            const std::string name = trim(s.substr(2, s.find("]]") - 2));
            table = name + "[" + std::to_string(array_count[name]++) + "]";
            t.headers.push_back({i, table});
        } else if (s[0] == '[') {
            table = trim(s.substr(1, s.find(']') - 1));
            t.headers.push_back({i, table});
        } else if (const auto eq = s.find('='); eq != std::string::npos) {
            const std::string value = strip_comment(s.substr(eq + 1));
            t.entries.push_back({i, table, trim(s.substr(0, eq)), value, kind_of(value)});
        }
    }
    return t;
}

std::string TomlLines::text() const {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

std::string TomlLines::with_value(const TomlEntry& e, const std::string& value) const {
    TomlLines c = *this;
    c.lines[e.line] = e.key + " = " + value;
    return c.text();
}

std::string TomlLines::without_line(std::size_t line) const {
    TomlLines c = *this;
    c.lines.erase(c.lines.begin() + static_cast<long>(line));
    return c.text();
}

std::string TomlLines::with_line_doubled(std::size_t line) const {
    TomlLines c = *this;
    c.lines.insert(c.lines.begin() + static_cast<long>(line), lines[line]);
    return c.text();
}

std::string TomlLines::with_line_after(std::size_t line, const std::string& inserted) const {
    TomlLines c = *this;
    c.lines.insert(c.lines.begin() + static_cast<long>(line) + 1, inserted);
    return c.text();
}

}  // namespace tribo::fuzz
