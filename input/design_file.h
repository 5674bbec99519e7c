#pragma once
// Loads a design study file (format: docs/formats.md, "Design files"; example
// cases/design/paper-charger.toml). Every key checked like the case files: an unknown key, a wrong
// type, a value outside its range, an unknown variable or outcome is an InputError naming the
// file, the key and the value.
#include "model/design_spec.h"

#include <string>
#include <vector>

namespace tribo::input {

// The design variables a study may vary, with the file's unit of each.
struct VariableInfo {
    const char* name;
    const char* unit;       // in the file
    double to_si;           // file unit -> the model's unit (mm -> m; deg and 1/s stay)
    double lo, hi;          // the widest range a file may give, in the file's unit
};
const std::vector<VariableInfo>& design_variables();

// `outcomes`: the names a constraint or an objective may use (the run outcomes of study/design).
model::DesignSpec load_design(const std::string& path, const std::vector<std::string>& outcomes);

}  // namespace tribo::input
