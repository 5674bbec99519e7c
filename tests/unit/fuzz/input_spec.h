#pragma once
// What the documented input formats allow (docs/formats.md, the header of cases/materials.toml,
// the messages of cases/): for each number the range of sensible values, for each TOML key
// whether it is required. The fuzz test expects a rejection (exit 2) for a value outside its
// range and allows either outcome inside it.
#include <optional>
#include <string>

namespace tribo::fuzz {

struct NumberDomain {
    double lo = -1e308, hi = 1e308;  // finite bounds
    bool lo_open = false, hi_open = false;
    bool whole = false;       // a count or a seed
    bool nonzero = false;     // pitch angle
    bool inf_ok = false;      // +inf allowed (Young's modulus of a rigid body; the all-times bin)
    bool empty_ok = false;    // CSV: an empty cell is allowed (dA of a bin without events)
    bool contains(double v) const;
};

enum class InputFile { case_file, materials, species_params, pair_params, contact_stats, particles, dA_distribution };
const char* name_of(InputFile f);

// The domain of a number key or column; nullopt for text (names, materials, sources).
std::optional<NumberDomain> number_domain(InputFile f, const std::string& key);
// True for the TOML keys a file must give (docs/formats.md: "required"; materials: every number
// but friction; cases: material, radius and count of a species, the charging tables).
bool required_key(InputFile f, const std::string& table, const std::string& key);

}  // namespace tribo::fuzz
