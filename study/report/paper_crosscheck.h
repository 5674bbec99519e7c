#pragma once
// Section 7 of the report: the shipped cross-check of our DEM by LIGGGHTS (tribo crosscheck,
// DEM_RESULTS/crosscheck/), read, never rerun.
#include "io/result_folder.h"
#include "study/campaigns/crosscheck.h"

#include <string>

namespace tribo::study {

struct ShippedCrosscheck {
    bool shipped = false;
    CrosscheckCounts baffle, bare_tube;  // the two charger cases; the same without the baffle
};

// The section's Markdown; copies crosscheck.csv beside the report. Without a shipped cross-check,
// a line saying how to make one.
std::string crosscheck_section(const std::string& dem_results, const io::StagedDirectory& dir, ShippedCrosscheck& counts);

}  // namespace tribo::study
