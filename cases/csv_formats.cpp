#include "cases/csv_formats.h"

namespace tribo::cases {

namespace {
CsvTable load_checked(const std::string& path, const std::vector<ColumnRule>& rules, const std::string& rows) {
    CsvTable t = CsvTable::load(path);
    t.require_rows(rows);
    t.check(rules);
    return t;
}
}  // namespace

CsvTable load_species_parameters(const std::string& path) {
    return load_checked(path,
                        {text_column("material"),
                         number_column("radius_mm", range::positive),
                         number_column("kappa_*", range::non_negative),
                         number_column("gamma_*", range::finite),
                         number_column("q0_avg_C", range::finite, false, false)},
                        "one row per species: material and radius");
}

CsvTable load_pair_parameters(const std::string& path) {
    return load_checked(path,
                        {text_column("material_a"),
                         text_column("material_b"),
                         number_column("radius_a_mm", range::positive),
                         number_column("radius_b_mm", range::positive),
                         number_column("kappa_*", range::non_negative),
                         number_column("gamma_*", range::finite)},
                        "one row per pair of species");
}

CsvTable load_saturation_charges(const std::string& path) {
    return load_checked(path,
                        {text_column("cup"),
                         text_column("particle"),
                         number_column("radius_mm", range::positive),
                         number_column("qsat_avg_C", range::finite),
                         number_column("ci95_C", range::non_negative, false, false)},
                        "one row per cup, particle and radius");
}

CsvTable load_sigma_sat_theory(const std::string& path) {
    CsvTable t = load_checked(path,
                              {text_column("group"),
                               text_column("row"),
                               number_column("radius_mm", range::positive),
                               number_column("sigma_sat_C_per_m2", range::finite),
                               text_column("same_or_wall")},
                              "one row per group, row and radius");
    for (std::size_t k = 0; k < t.rows(); ++k)
        if (t.text(k, "same_or_wall") != "yes" && t.text(k, "same_or_wall") != "no") t.fail(k, "same_or_wall", "must be yes or no");
    return t;
}

CsvTable load_experiments(const std::string& path) {
    return load_checked(path,
                        {text_column("case_id"),
                         text_column("condition"),
                         number_column("bulk_charge_C", range::finite),
                         number_column("ci95_C", range::non_negative)},
                        "one row per sample and condition");
}

}  // namespace tribo::cases
