#pragma once
// The DEM comparison from a results folder's comparison.csv (written by tribo dem --all): its
// ranges and experiments, with the agreement criteria (agreement.h) applied once more from the
// numbers, not read back from the flags.
#include "io/table.h"
#include "study/core/agreement.h"

#include <array>
#include <map>
#include <string>

namespace tribo::study {

struct DemComparison {
    io::Table table;
    std::map<std::string, std::array<double, 3>> baffle_range;     // sample -> min, avg, max [C]
    std::map<std::string, std::array<double, 3>> no_baffle_range;  // the bare-tube runs
    AgreementCount baffle, no_baffle;  // rows with an experiment
};

DemComparison dem_comparison(const std::string& samples_dir);

}  // namespace tribo::study
