#pragma once
// Loads a free-fall separator file (format: docs/formats.md, "Separator files"; example
// cases/separator/bench-plates.toml). Lengths in mm and the voltage in kV in the file, SI here.
// Every key checked: an unknown key, a wrong type or a value outside its range is an InputError
// naming the file, the key and the value.
#include "model/separator.h"

#include <string>

namespace tribo::input {

model::SeparatorSpec load_separator(const std::string& path);

}  // namespace tribo::input
