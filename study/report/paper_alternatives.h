#pragma once
// Part of section 6 of `tribo paper`: the alternatives tried against the calibration targets
// (RESULTS/alternatives/<name>/, each made by `tribo fit --check cases/alternatives/<name>.toml`),
// tabled beside one another on the fit's scale: what each changes (the first comment line of its
// inputs), its two acceptance counts (PP/PW inside its CI, both ends within 25%) and its chi^2.
// Read from the shipped folders, nothing rerun.
#include "io/table.h"

#include <string>
#include <vector>

namespace tribo::study {

struct AlternativeCheck {
    std::string name, what;  // folder name; the first comment line of its inputs.toml
    int rows = 0, pp_inside = 0, ends_within = 0;
    double chi2 = 0.0;
    std::vector<std::pair<std::string, double>> case_chi2;  // each target case's three terms
};

// Every RESULTS/alternatives/*/ holding check.txt, by name; none if the folder is missing.
std::vector<AlternativeCheck> alternative_checks(const std::string& alternatives_dir);

io::Table alternatives_table(const std::vector<AlternativeCheck>& checks);

}  // namespace tribo::study
