#pragma once
// Runs gnuplot on a script file, with the script's png_file and svg_file variables set to the
// given paths, and checks that it succeeded. No shell is involved (posix_spawn).
#include <filesystem>
#include <string>

namespace tribo::plots::detail {

struct GnuplotRun {
    std::string program;               // "gnuplot", or a path; run as PROGRAM -d
    std::filesystem::path script;      // loaded with `load`
    std::filesystem::path png, svg;    // where the script's outputs go
    std::filesystem::path err, commands; // scratch files: gnuplot's output and its standard input
};

// Throws std::runtime_error if the program cannot be started, is not found, exits non-zero
// (the message quotes its stderr) or leaves an output that is not a complete PNG or SVG.
void run_gnuplot(const GnuplotRun& run);

}  // namespace tribo::plots::detail
