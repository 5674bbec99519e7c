#pragma once
// The inputs the paper does not publish: each declared once, in one file
// (cases/unpublished.toml), with its default, a plausible range and the source of both. A case
// names that file; every value a run used is recorded in its run.toml with where it came from.
// Plain data: input/unpublished.h loads, validates and applies it.
#include <optional>
#include <string>
#include <vector>

namespace tribo::model {

struct DeclaredInput {
    std::string name;    // e.g. "youngs_modulus.PTFE"; what studies, [inputs] tables and reports call it
    std::string target;  // where the value acts, e.g. "material.PTFE.youngs_modulus_Pa" (input/unpublished.h)
    std::string unit;    // SI unit of value, low and high ("-" for none)
    bool log_scale = false;  // screened and fitted on a logarithmic scale
    double low = 0.0, high = 0.0;
    // Absent: the value already held where the target lives (the materials file or the case),
    // so that each number has one home.
    std::optional<double> default_value;
    std::vector<std::string> choices;  // a reading, not a number: value = index into choices
    std::string default_source, range_source;

    bool categorical() const { return !choices.empty(); }
};

struct DeclaredInputs {
    std::string path;
    std::vector<DeclaredInput> inputs;
};

// One value in force for a run.
struct InputValue {
    std::string name, target;
    double value = 0.0;    // SI; for a reading, the index into the declaration's choices
    std::string origin;    // "declared default", "materials file", "case file" or "case [inputs]"
};

}  // namespace tribo::model
