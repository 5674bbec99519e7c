#pragma once
// Checks on written figures, for the tests and for the main program's own checks: is a file a
// complete PNG or SVG, and which numbers does a figure's script or CSV hold.
//
// read_script_data and read_csv_data return rows {x, y, y_low, y_high} in series order (NaN
// where the file says NaN), so that "the plot's data table equals the CSV beside it" is one
// comparison. Both throw std::runtime_error naming the file and line if it cannot be read or a
// row is not four numbers.
#include <filesystem>
#include <vector>

namespace tribo::plots {

// An 8-byte PNG signature, then chunks whose lengths and CRCs are consistent: IHDR first (13
// bytes, non-zero width and height), IEND last and ending exactly at the end of the file.
bool is_png(const std::filesystem::path& path);

// Text that starts (after whitespace) with "<?xml" or "<svg", contains an <svg element and ends
// with "</svg>" (modulo whitespace). A check for completeness, not a full XML parser.
bool is_svg(const std::filesystem::path& path);

// The rows inside the script's datablocks ($name << EOD ... EOD), '#' lines skipped.
std::vector<std::vector<double>> read_script_data(const std::filesystem::path& path);

// The x,y,y_low,y_high columns of the CSV's data rows ('#' lines and the header skipped).
std::vector<std::vector<double>> read_csv_data(const std::filesystem::path& path);

}  // namespace tribo::plots
