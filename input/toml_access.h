#pragma once
// Small helpers over toml11 that turn every wrong key, type or value into an InputError naming
// the file, the dotted key and the value.
#include "model/input_error.h"

#include <toml.hpp>

#include <set>
#include <string>
#include <vector>

namespace tribo::input {

// A parsed TOML document together with its file name, for error messages.
struct TomlDocument {
    std::string path;
    toml::value root;
};

// Reads through io::read_input_file (a regular file of at most io::max_toml_bytes) and refuses a
// shape no tribo input has (toml_shape.h: nesting, array length, value and table counts) before
// toml11 parses it; a UTF-8 byte-order mark is skipped; CRLF line ends are TOML. `origin` says where
// the path came from (an option or a case key).
TomlDocument parse_toml_file(const std::string& path, const std::string& origin = "");

// `s` as a TOML string, written by toml11's serializer (quotes, backslashes, newlines and control
// characters escaped), so that a name written back into case.toml or run.toml reads back as itself.
std::string toml_string(const std::string& s);

// The value as written in the file, for error messages.
std::string toml_text(const toml::value& v);

// A number (TOML integer or float) at `key` of table `t`; `where` is the dotted path of t.
double require_number(const TomlDocument& doc, const toml::value& t, const std::string& where, const std::string& key);
std::string require_string(const TomlDocument& doc, const toml::value& t, const std::string& where, const std::string& key);
const toml::value& require_table(const TomlDocument& doc, const toml::value& t, const std::string& where,
                                 const std::string& key);
bool has_key(const toml::value& t, const std::string& key);
// Whether an integer's literal, as written in the file, fits a 64-bit integer: toml11 3.7 saturates
// larger literals at the extremes without a word, so the literal is read again.
bool integer_literal_fits(const toml::value& v);
// Keys of a table in sorted order (toml11 tables are unordered).
std::vector<std::string> sorted_keys(const toml::value& t);
// Throws for any key of t outside `allowed`.
void reject_unknown_keys(const TomlDocument& doc, const toml::value& t, const std::string& where,
                         const std::set<std::string>& allowed);
std::string join_key(const std::string& where, const std::string& key);

}  // namespace tribo::input
