#pragma once
// A DEM result fed to a free-fall separator (`tribo separate CASE --dem DIR`): every particle that
// left the charger, with its exit charge of each parameter set (particles.csv) and its mass (its
// species' radius and its material's density with the run's declared inputs in force: the case
// checked against DIR/case.toml by study/core/dem_case_match.h), falls through the plates
// of a separator file (separator/free_fall.h) to a bin; then grade and recovery per species on each
// electrode's side (separator/grade_recovery.h).
#include "io/table.h"
#include "model/separator.h"
#include "study/core/context.h"

#include <string>
#include <vector>

namespace tribo::study {

struct SeparationResult {
    io::Table landings;        // one row per particle and parameter set
    io::Table grade_recovery;  // per parameter set and species
    io::Table bins;            // mass per bin, parameter set and species
    int particles = 0;         // that left the charger and were separated
};

// InputError (naming the file) for a folder that is not a run of the case, without particles.csv,
// a run without charging, or a run no particle left.
SeparationResult separate_dem_result(const Context& ctx, const std::string& case_file, const std::string& dem_dir,
                                     const model::SeparatorSpec& s);

}  // namespace tribo::study
