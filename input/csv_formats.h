#pragma once
// The formats of the paper's tables (cases/paper/) and of charging parameter tables in their
// format, as column rules for CsvTable::check: each loader reads the file, checks every number
// of the columns it knows against its physical range and requires at least one data row.
// `origin` says where the path came from (CsvTable::load).
#include "input/csv_table.h"

#include <string>

namespace tribo::input {

// Table 3 format (species_params.csv): material, radius_mm > 0, kappa_* >= 0, gamma_* finite
// (a sign: charged negative or positive), q0_avg_C finite.
CsvTable load_species_parameters(const std::string& path, const std::string& origin = "");
// Tables 4-6 format (pair_params.csv): material_a/b, radius_a_mm, radius_b_mm > 0, kappa_* >= 0,
// gamma_* finite.
CsvTable load_pair_parameters(const std::string& path, const std::string& origin = "");
// Table 1 format (saturation_charge.csv): cup, particle, radius_mm > 0, qsat_avg_C finite,
// ci95_C >= 0.
CsvTable load_saturation_charges(const std::string& path, const std::string& origin = "");
// Table 2 format (sigma_sat_theory.csv): group, row, radius_mm > 0, sigma_sat_C_per_m2 finite,
// same_or_wall yes or no.
CsvTable load_sigma_sat_theory(const std::string& path, const std::string& origin = "");
// Tables 8-9 (experiments.csv): case_id, condition, bulk_charge_C finite, ci95_C >= 0.
CsvTable load_experiments(const std::string& path, const std::string& origin = "");

}  // namespace tribo::input
