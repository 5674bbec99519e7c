#pragma once
// `tribo calibrate --area-consistent`: the paper's Tables 3-6 rescaled to this code's contact areas
// (study/calibration/area_consistent_kappa.h), with our areas from the apparatus collisions of verify/apparatus (CVODE).
#include "study/calibration/charging_table_rows.h"
#include "verify/apparatus.h"

#include <map>
#include <string>
#include <vector>

namespace tribo::input { class MaterialLibrary; }

namespace tribo::study {

struct AreaConsistentSpecies {
    SpeciesRow paper, consistent;
    double paper_area_m2, our_area_m2, self_ratio;  // Eq. 19 area, our same-species collision, their ratio
};
struct AreaConsistentPair {
    PairRow paper, consistent;
    double ratio;
};

struct AreaConsistentTables {
    std::vector<AreaConsistentSpecies> species;
    std::vector<AreaConsistentPair> pairs;
    std::vector<io::Table> tables;  // side by side: species, pairs
    io::CsvRows species_csv, pair_csv;  // the consistent tables in the Table 3 and Tables 4-6 formats
};

// One species' similar-contact areas: Eq. 19's paper area and ours from the PP apparatus impact of
// `s` (drop height and angle; CVODE), and their ratio; `consistent` with the wall ratio 1.
AreaConsistentSpecies self_areas(const input::MaterialLibrary& lib, const SpeciesRow& paper, const verify::ApparatusSettings& s);

// wall_area_ratio: dA_paper / dA_ours of wall contacts (declared; the paper gives no wall area), > 0;
// wall_area_factor: its factor per material (absent: 1; the declared wall_area_factor_<M>).
// The same-species collisions are the PP apparatus impact of `s` (drop height and angle).
AreaConsistentTables area_consistent_tables(const input::MaterialLibrary& lib, const std::string& species_csv,
                                            const std::string& pair_csv, double wall_area_ratio,
                                            const verify::ApparatusSettings& s,
                                            const std::map<std::string, double>& wall_area_factor = {});

}  // namespace tribo::study
