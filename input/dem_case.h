#pragma once
// A DEM case file (TOML): species and counts, the charger, the feed and the run settings.
// Lengths are millimetres in the file (named *_mm) and metres here. Validated once, at load:
// every error names the file, the key and the value.
#include "input/material_library.h"
#include "model/dem_case.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tribo::input {

// The case with every default filled in, as TOML (written beside every result).
std::string resolved_toml(const model::DemCase& c);

// Where a case without a `materials =` line finds its materials file, in this order:
//   1. the file the user chose for the command (`chosen`: --materials FILE, else materials.toml of
//      --cases DIR or of TRIBO_CASES);
//   2. ../materials.toml beside the case file (the documented default; the shipped layout);
//   3. `path` when not chosen (the program's materials file: the source tree's).
// None found: an InputError naming the case file and case.materials, and what was tried.
// A case with the line uses its file (relative to the case file); if the user gave --materials
// (`option`) naming another file, the case is refused rather than the option ignored.
struct MaterialsDefault {
    std::string path;     // the command's materials file; empty: none
    bool chosen = false;  // the user named it (option or environment)
    std::string option;   // "--materials" when that option named `path`; empty otherwise
};

// Loads and validates; `lib` is loaded from the case's materials file by the caller's choice:
// load_dem_case reads it itself to check material names.
model::DemCase load_dem_case(const std::string& path, const MaterialsDefault& materials = {});

// Checks that do not depend on the file syntax (also used for cases built in code).
void validate(const model::DemCase& c, const MaterialLibrary& lib);

}  // namespace tribo::input
