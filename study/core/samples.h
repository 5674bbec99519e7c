#pragma once
// The samples of Table 7 (cases/samples/*.toml) and where their DEM results live: one result
// folder per sample and condition, named <case name>-baffle or <case name>-no-baffle.
#include "model/dem_case.h"

#include <string>
#include <vector>

namespace tribo::study {

// The sample case files of cases_dir/samples, sorted by name.
std::vector<std::string> sample_case_files(const std::string& cases_dir);

// "baffle" or "no-baffle": the condition column of Tables 8-9 (cases/paper/experiments.csv).
inline std::string condition_of(const model::DemCase& c) { return c.charger.baffle ? "baffle" : "no-baffle"; }

// The result folder of a sample run inside a results folder's samples/.
inline std::string sample_folder_name(const std::string& case_name, const std::string& condition) {
    return case_name + "-" + condition;
}
inline std::string sample_folder_name(const model::DemCase& c) { return sample_folder_name(c.name, condition_of(c)); }

}  // namespace tribo::study
