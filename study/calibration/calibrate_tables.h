#pragma once
// The calibration tables of `tribo calibrate`: Eq. 15 fitted to Table 1, Table 2 reproduced,
// Gamma_PW of Table 3 by Eq. 13, Gamma_PP of Tables 4-6 by Eq. 14, each beside the paper's number.
#include "dem/charging/calibration.h"
#include "io/table.h"

#include <string>
#include <vector>

namespace tribo::study {

struct CalibrationCheck {
    std::string what;     // e.g. "Table 2 PTFE/PTFE 0.794 mm"
    double computed, published, rel_diff;
    double tolerance;     // < 0: a finding, not a check
    bool passes() const { return tolerance < 0 || rel_diff <= tolerance; }
};

struct Calibration {
    std::vector<charging::SaturationFit> fits;
    std::vector<io::Table> tables;
    std::vector<CalibrationCheck> checks;
};

// paper_dir holds saturation_charge.csv, sigma_sat_theory.csv, species_params.csv, pair_params.csv.
Calibration calibrate_paper(const std::string& paper_dir);

// A user's own saturation CSV (Table 1 format): Eq. 15 at the given radii, and Gamma_PW where an
// aluminium (wall) cup is present.
io::Table calibrate_user(const std::string& csv, const std::vector<double>& radii_m, const std::string& wall_cup);

}  // namespace tribo::study
