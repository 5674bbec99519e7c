#include "input/toml_shape.h"

#include <algorithm>
#include <vector>

namespace tribo::input {

namespace {

class Scanner {
public:
    explicit Scanner(std::string_view t) : t_(t) {}

    TomlShape run() {
        while (i_ < t_.size()) {
            const char c = t_[i_];
            if (c == '\n') {
                ++line_;
                ++i_;
                if (stack_.empty()) expect_key_ = true;  // a new line at the top starts a key or a header
            } else if (c == ' ' || c == '\t' || c == '\r') {
                ++i_;
            } else if (c == '#') {
                while (i_ < t_.size() && t_[i_] != '\n') ++i_;
            } else if (expect_key_ && c == '[' && stack_.empty()) {
                header();
            } else if (expect_key_ && c == '}' && !stack_.empty() && stack_.back().open == '{') {
                close();  // {} or a trailing comma: toml11 says which is wrong
                ++i_;
            } else if (expect_key_) {
                key();
            } else {
                value_char(c);
            }
        }
        return s_;
    }

private:
    struct Open {
        char open;
        std::size_t depth;     // depth of what is inside
        std::size_t elements;  // array elements so far (commas + 1 once one was seen)
        bool has_element;
    };

    void reach(std::size_t depth) {
        if (depth > s_.deepest) {
            s_.deepest = depth;
            s_.deepest_line = line_;
        }
    }

    // A quoted string from i_ (at its first quote) to after its last quote; an unterminated one
    // ends at the line's end (one-line) or the text's end (triple-quoted).
    void skip_string() {
        const char q = t_[i_];
        const bool triple = t_.substr(i_, 3) == std::string_view(q == '"' ? "\"\"\"" : "'''");
        i_ += triple ? 3 : 1;
        while (i_ < t_.size()) {
            const char c = t_[i_];
            if (q == '"' && c == '\\') {
                i_ += 2;
                continue;
            }
            if (c == '\n') {
                if (!triple) return;  // the parser refuses an unterminated one-line string
                ++line_;
            }
            if (c == q && (!triple || t_.substr(i_, 3) == std::string_view(q == '"' ? "\"\"\"" : "'''"))) {
                i_ += triple ? 3 : 1;
                // A triple-quoted string may end with up to two more quotes (TOML 1.0).
                while (triple && i_ < t_.size() && t_[i_] == q) ++i_;
                return;
            }
            ++i_;
        }
    }

    // The parts of a dotted key from i_, up to `end` ('=' for a key, ']' for a header) or a line end.
    std::size_t key_parts(char end) {
        std::size_t parts = 1;
        while (i_ < t_.size() && t_[i_] != end && t_[i_] != '\n') {
            const char c = t_[i_];
            if (c == '"' || c == '\'') {
                skip_string();
            } else {
                if (c == '.') ++parts;
                ++i_;
            }
        }
        return parts;
    }

    void header() {
        const bool array = t_.substr(i_, 2) == "[[";
        i_ += array ? 2 : 1;
        header_depth_ = key_parts(']') + (array ? 1 : 0);
        reach(header_depth_);
        ++s_.tables;
        while (i_ < t_.size() && t_[i_] == ']') ++i_;
    }

    void key() {
        const std::size_t base = stack_.empty() ? header_depth_ : stack_.back().depth;
        value_depth_ = base + key_parts('=');
        reach(value_depth_);
        ++s_.values;
        if (i_ < t_.size() && t_[i_] == '=') ++i_;
        expect_key_ = false;
    }

    // An array is one level more than what holds it; an inline table is the table its key names
    // (its keys add their parts), as a [header] is.
    void open(char c) {
        const bool in_array = !stack_.empty() && stack_.back().open == '[';
        if (in_array) element();
        const std::size_t outer = in_array ? stack_.back().depth : value_depth_;
        const std::size_t depth = c == '[' ? outer + 1 : outer;
        reach(depth);
        stack_.push_back({c, depth, 0, false});
        expect_key_ = c == '{';
    }

    void close() {
        stack_.pop_back();
        expect_key_ = false;
    }

    void element() {
        Open& a = stack_.back();
        if (a.has_element) return;
        a.has_element = true;
        ++a.elements;
        ++s_.values;
        if (a.elements > s_.longest_array) {
            s_.longest_array = a.elements;
            s_.longest_array_line = line_;
        }
    }

    void value_char(char c) {
        if (c == '[' || c == '{') {
            open(c);
            ++i_;
            return;
        }
        if ((c == ']' || c == '}') && !stack_.empty()) {
            close();
            ++i_;
            return;
        }
        if (c == ',' && !stack_.empty()) {
            if (stack_.back().open == '[') {
                stack_.back().has_element = false;  // the next element counts when it starts
            } else {
                expect_key_ = true;
            }
            ++i_;
            return;
        }
        if (!stack_.empty() && stack_.back().open == '[') element();
        if (c == '"' || c == '\'') {
            skip_string();
        } else {
            ++i_;
        }
    }

    std::string_view t_;
    std::size_t i_ = 0, line_ = 1;
    bool expect_key_ = true;
    std::size_t header_depth_ = 0;  // the current table's depth (its header's parts)
    std::size_t value_depth_ = 0;   // the depth of the value being read at the top of a line
    std::vector<Open> stack_;
    TomlShape s_;
};

}  // namespace

TomlShape toml_shape(std::string_view text) { return Scanner(text).run(); }

}  // namespace tribo::input
