#pragma once
// The structure of a TOML text measured without parsing it, in one linear pass: how deep it
// nests, how long its longest array is, how many values, keys and tables it holds. toml11 3.7
// recurses per nesting level (a dotted key or header is one level per part), copies an array
// element by element as it grows and builds one table per dotted part, so a 10 kB file can cost it
// minutes of CPU; parse_toml_file checks this shape against bounds first, so a hostile file is
// refused in milliseconds.
#include <cstddef>
#include <string_view>

namespace tribo::input {

struct TomlShape {
    std::size_t deepest = 0;        // tables and arrays inside each other: a header [a.b.c] is 3
                                    // deep, [[a]] 2; a key x.y = [1] under [a.b.c] reaches 6
                                    // (each key part, each array), as does x = {y = [1]}
    std::size_t deepest_line = 0;   // the line (from 1) where the deepest nesting is reached
    std::size_t longest_array = 0;  // elements of the longest array
    std::size_t longest_array_line = 0;
    std::size_t values = 0;         // keys plus array elements: what toml11 allocates a value for
    std::size_t tables = 0;         // [table] and [[array of tables]] headers
};

// Strings ('...', "...", and their triple-quoted forms) and comments are skipped; what is not
// TOML is measured as far as it goes and left to the parser to refuse.
TomlShape toml_shape(std::string_view text);

}  // namespace tribo::input
