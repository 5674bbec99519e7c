#pragma once
// A TOML file seen as lines, enough to mutate the simple files of cases/ (one `key = value` per
// line, [table] and [[array]] headers): each key line with the dotted name the program uses in
// its messages (case.seed, species[1].radius_mm, material.PTFE.poisson_ratio, pair[0].friction).
#include <string>
#include <vector>

namespace tribo::fuzz {

enum class TomlKind { number, string, boolean, array };

struct TomlEntry {
    std::size_t line;   // index into TomlLines::lines
    std::string table;  // program's name of the enclosing table: "case", "species[0]", "" for the root
    std::string key;    // the bare key
    std::string value;  // the value as written (trailing comment removed)
    TomlKind kind;
    std::string dotted() const { return table.empty() ? key : table + "." + key; }
};

struct TomlHeader {
    std::size_t line;
    std::string table;  // as in TomlEntry::table
};

struct TomlLines {
    std::vector<std::string> lines;
    std::vector<TomlEntry> entries;
    std::vector<TomlHeader> headers;

    static TomlLines parse(const std::string& text);
    std::string text() const;  // lines joined with '\n'
    // Copies with one line changed, removed, doubled, or inserted after `line`.
    std::string with_value(const TomlEntry& e, const std::string& value) const;
    std::string without_line(std::size_t line) const;
    std::string with_line_doubled(std::size_t line) const;
    std::string with_line_after(std::size_t line, const std::string& inserted) const;
};

}  // namespace tribo::fuzz
