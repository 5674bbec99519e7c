#pragma once
// What the tests that run the program share: a scratch folder of their own and whole files.
#include <filesystem>
#include <string>

namespace tribo::test {

// `prefix`-PID under the system's temporary folder, made on the first call (one per test process).
std::filesystem::path scratch_dir(const std::string& prefix);

// The whole file as bytes ("" if it cannot be read).
std::string read_file(const std::filesystem::path& p);

// `text` with the first `from` replaced by `to`; std::invalid_argument if `from` is not in it (a
// test's mutation that no longer applies must fail, not pass unmutated).
std::string replaced(std::string text, const std::string& from, const std::string& to);

// Writes `text` to `p`, making its folder first.
void write_file(const std::filesystem::path& p, const std::string& text);

}  // namespace tribo::test
