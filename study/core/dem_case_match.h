#pragma once
// Whether a DEM result folder is a run of a given case: `tribo reduced CASE --dem DIR` drives the
// surrogate with DIR's contact statistics, so DIR's resolved case (DIR/case.toml) must be CASE
// as that run ran it. The declared inputs the run took from a study or an inputs file (a
// calibration) are set on CASE first, so that the surrogate's charging uses them too; then every
// field of the two resolved cases is compared.
#include "model/dem_case.h"

#include <string>

namespace tribo::study {

// `c` with the declared inputs of the run in `dem_dir` whose source (the comment of each
// [inputs] line of its case.toml) is not the case file, the materials file or a declared
// default. Then InputError naming DIR/case.toml, the first differing key and both values if any
// field differs, except the file paths ([case] source_file, materials, unpublished) and the
// charging tables with the field model the surrogate leaves out ([charging] species_parameters,
// pair_parameters, channels, near_field, near_field_cutoff_mm, baffle_images, tube_images).
// A missing DIR/case.toml is an InputError too.
model::DemCase case_of_dem_run(const model::DemCase& c, const std::string& dem_dir);

}  // namespace tribo::study
