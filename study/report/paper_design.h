#pragma once
// Section 8 of the report: the shipped design study (`tribo design cases/design/paper-charger.toml`,
// its results in DEM_RESULTS/design/paper-charger): the chosen design against the paper's on each
// objective with Welch's interval, and the surfaces' leave-one-out errors against the replicate
// scatter. Every number read from the study's CSV files.
#include <string>

namespace tribo::study {

// The section's Markdown; a note instead when `results` holds no design study.
std::string design_section(const std::string& results);

}  // namespace tribo::study
