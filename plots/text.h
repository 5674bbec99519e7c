#pragma once
// Text pieces shared by the CSV and the script writers: numbers that read back exactly, and
// strings quoted for gnuplot, CSV and the shell.
#include <string>

namespace tribo::plots::detail {

// The shortest text that reads back to the same double ("0.1", "1e-05"); "NaN" for NaN.
std::string number(double v);

// A gnuplot string expression that nothing can execute: gnuplot runs a backquoted shell command
// inside double-quoted strings, but never inside single-quoted ones, so the text goes in single
// quotes (a quote doubled); a newline becomes the expression '."\n".' (a double-quoted string
// holding only the escape), other control characters become spaces.
std::string gnuplot_string(const std::string& s);

// A CSV field, always quoted, '"' doubled; newlines become spaces.
std::string csv_field(const std::string& s);

// One line of a '#' comment: newlines and other control characters become spaces.
std::string one_line(const std::string& s);

}  // namespace tribo::plots::detail
