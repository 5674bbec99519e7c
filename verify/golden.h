#pragma once
// Golden answers of `tribo verify normal` and `tribo verify oblique`: a handful of
// representative collisions and their CVODE key outputs, kept as text files beside the code
// (verify/golden/*.out, as SUNDIALS keeps the .out files of its examples). The files are written
// once from a trusted version (`tribo verify golden --write verify/golden`); a test recomputes
// every value through the library and compares.
#include "verify/verlet_collision.h"

#include <string>
#include <utility>
#include <vector>

namespace tribo::verify {

struct GoldenCase {
    std::string name;
    std::string command;  // the same collision as a `tribo verify ...` command line
    bool oblique;
    StepperCollisionInput collision;
};

// The representative collisions of `verify normal` (oblique = false) or `verify oblique`.
std::vector<GoldenCase> golden_cases(bool oblique);

// The key outputs of a case from CVODE, as (name with unit, value) in the file's order.
std::vector<std::pair<std::string, double>> golden_values(const GoldenCase& c);

// The whole file for `verify normal` or `verify oblique`, with its header.
std::string golden_file_text(bool oblique);

struct GoldenEntry {
    std::string case_name, quantity;
    double value;
};
// Parses a golden file: "[case]" lines open a case, "quantity = value" lines follow; '#' comments
// and "command = ..." lines are skipped.
std::vector<GoldenEntry> parse_golden_file(const std::string& text);

}  // namespace tribo::verify
