#pragma once
// The loader of calibration targets (model/calibration_target.h) in the simulation_calibration.csv
// format: '#' comment lines, then
//   case_id,sim_range_end_a_C,sim_range_end_b_C,pp_over_pw,pp_over_pw_ci95,source
// read by the strict CsvTable. Every refusal is an InputError naming the file, the key
// ("row R (line L), COLUMN", or "column C" for a missing one) and the value:
//   - a missing column; no data rows;
//   - a case_id not among `known_cases` (e.g. the shipped DEM cases), or one given twice;
//   - range ends not finite numbers; pp_over_pw not a number > 0;
//   - pp_over_pw_ci95 not a finite number > 0 (a target without an uncertainty cannot be weighted);
//   - an empty source.
// The range ends are stored sorted (low, high), whichever order the file gives them in.
#include "model/calibration_target.h"

#include <string>
#include <vector>

namespace tribo::input {

std::vector<model::CalibrationTarget> load_calibration_targets(const std::string& path,
                                                               const std::vector<std::string>& known_cases,
                                                               const std::string& origin = "");

}  // namespace tribo::input
