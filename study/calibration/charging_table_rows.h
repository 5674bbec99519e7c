#pragma once
// Rows of the charging parameter tables in memory (SI), read from and written to their CSV formats:
// Table 3 (species_params.csv: per species kappa_pp_self, kappa_pw, gamma_pw, q0) and Tables 4-6
// (pair_params.csv: per pair of different species kappa_pp, gamma_pp). What is written loads with
// input::load_species_parameters / load_pair_parameters and so serves as a case's
// species_parameters / pair_parameters.
#include "input/csv_table.h"
#include "io/table.h"

#include <string>
#include <vector>

namespace tribo::study {

// The paper's min/avg/max: a parameter at the ends of the 95% confidence intervals of its inputs.
struct ParameterRange {
    double min = 0.0, avg = 0.0, max = 0.0;
};

struct SpeciesRow {
    std::string material;
    double radius_m = 0.0;
    ParameterRange kappa_pp_self, kappa_pw;  // Eqs. 18-19, Eq. 16 [-]
    ParameterRange gamma_pw;                 // Eq. 13 [V/m]; "max" is the largest magnitude
    double q0_avg_C = 0.0;
    std::string note;  // written as the text column `note` when any row has one
};

struct PairRow {
    std::string material_a;
    double radius_a_m = 0.0;
    std::string material_b;
    double radius_b_m = 0.0;
    ParameterRange kappa_pp;  // Eq. 17 [-]
    ParameterRange gamma_pp;  // Eq. 14, Gamma_ab [V/m]
    std::string source;
};

// From tables loaded by input::load_species_parameters / load_pair_parameters.
std::vector<SpeciesRow> species_rows(const input::CsvTable& t);
std::vector<PairRow> pair_rows(const input::CsvTable& t);

// The tables in these formats: CSV numbers written so that they read back exactly, `comment` in
// its '#' lines; text with the main figures of each row (a pair named "PTFE 1.59 mm / PA66 1.59 mm").
io::Table species_table(const std::vector<SpeciesRow>& rows, const std::string& comment);
io::Table pair_table(const std::vector<PairRow>& rows, const std::string& comment);
io::CsvRows species_csv(const std::vector<SpeciesRow>& rows, const std::string& comment);
io::CsvRows pair_csv(const std::vector<PairRow>& rows, const std::string& comment);

std::string species_name(const std::string& material, double radius_m);  // "PTFE 1.59 mm"

}  // namespace tribo::study
