#pragma once
// Section 7 of the report: the shipped cross-check of our DEM by LIGGGHTS (tribo crosscheck,
// DEM_RESULTS/crosscheck/), read, never rerun.
#include "io/output.h"

#include <string>

namespace tribo::study {

struct CrosscheckCounts {
    bool shipped = false;
    int agree = 0, narrow = 0, quantities = 0, min_seeds = 0;
};

// The section's Markdown; copies crosscheck.csv beside the report. Without a shipped cross-check,
// a line saying how to make one.
std::string crosscheck_section(const std::string& dem_results, const io::StagedDirectory& dir, CrosscheckCounts& counts);

}  // namespace tribo::study
