#pragma once
// A DEM case file (TOML): species and counts, the charger, the feed and the run settings.
// Lengths are millimetres in the file (named *_mm) and metres here. Validated once, at load:
// every error names the file, the key and the value.
#include "cases/material_library.h"
#include "model/dem_case.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tribo::cases {

// The case with every default filled in, as TOML (written beside every result).
std::string resolved_toml(const model::DemCase& c);

// Loads and validates; `lib` is loaded from the case's materials file by the caller's choice:
// load_dem_case reads it itself to check material names.
model::DemCase load_dem_case(const std::string& path);

// Checks that do not depend on the file syntax (also used for cases built in code).
void validate(const model::DemCase& c, const MaterialLibrary& lib);

}  // namespace tribo::cases
