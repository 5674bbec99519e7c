#include "cases/toml_access.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace tribo::cases {

std::string join_key(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
}

TomlDocument parse_toml_file(const std::string& path) {
    std::ifstream probe(path);
    if (!probe) throw InputError(path, "(file)", path, "cannot be opened for reading");
    try {
        return TomlDocument{path, toml::parse(path)};
    } catch (const toml::syntax_error& e) {
        throw InputError(path, "(syntax)", "", std::string("is not valid TOML:\n") + e.what());
    }
}

std::string toml_text(const toml::value& v) {
    if (v.is_string()) return v.as_string().str;
    std::ostringstream s;
    s << v;
    std::string text = s.str();
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
}

bool has_key(const toml::value& t, const std::string& key) { return t.is_table() && t.contains(key); }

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
