#pragma once
// Judges one run against its mutant's expectation. A run fails when it crashed (a signal), hung
// (killed at the time limit), left a sanitizer report, exited other than 0 or 2 (1 is tribo's
// code for an internal error, never right for a problem of the input), rejected nonsense
// without naming the file, the key and the value (tribo: error: FILE: KEY = 'VALUE': problem),
// accepted nonsense, or wrote NaN or infinity into an output of a successful run.
#include "mutant.h"
#include "scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace tribo::fuzz {

struct ErrorLine {
    std::string source, key, value, problem;
};
// The first "tribo: error: SOURCE: KEY = 'VALUE': PROBLEM" of the program's stderr.
std::optional<ErrorLine> parse_error(const std::string& err);

// NaN or infinity written as text ("nan", "-inf", "infinity", any case) in `text`, except the
// documented sentinels of `file_name` (the all-times bins of contact_stats.csv, t_hi_s = inf,
// and a rigid body's youngs_modulus_Pa = inf in a copied materials file). Returns the first.
std::optional<std::string> non_finite_text(const std::string& file_name, const std::string& text);

// Empty when the run is right; otherwise one line per problem.
std::vector<std::string> judge(const Mutant* m, const RunOutcome& run);

}  // namespace tribo::fuzz
