#include "input/csv_formats.h"

#include <set>
#include <utility>
#include <vector>

namespace tribo::input {

namespace {
CsvTable load_checked(const std::string& path, const std::vector<ColumnRule>& rules, const std::string& rows,
                      const std::string& origin) {
    CsvTable t = CsvTable::load(path, origin);
    t.require_rows(rows);
    t.check(rules);
    return t;
}

// Validity limits of the charging parameters (Eqs. 12-19). Gamma is a field: air breaks down near
// 3e6 V/m and the paper's fits reach 4.2e6 V/m; 1e8 V/m is beyond any surface in air. kappa is a
// dimensionless efficiency (the paper's reach 2.8e3); 1e6 leaves room.
constexpr Range field{-1e8, 1e8, false, false, false, "must lie in [-1e8, 1e8] V/m"};
constexpr Range efficiency{0.0, 1e6, false, false, false, "must lie in [0, 1e6]"};

// Refuses a second row with the same key (the columns `key`): a table that gives two values for
// one species or pair is ambiguous.
void refuse_duplicate_rows(const CsvTable& t, const std::vector<std::string>& key, bool unordered_pair) {
    std::set<std::vector<std::string>> seen;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        std::vector<std::string> v;
        for (const std::string& c : key) v.push_back(t.text(k, c));
        if (unordered_pair && v.size() == 4 && std::make_pair(v[2], v[3]) < std::make_pair(v[0], v[1]))
            v = {v[2], v[3], v[0], v[1]};
        if (!seen.insert(v).second) t.fail(k, key.front(), "gives this species or pair a second time");
    }
}
}  // namespace

CsvTable load_species_parameters(const std::string& path, const std::string& origin) {
    CsvTable t = load_checked(path,
                              {text_column("material"),
                               number_column("radius_mm", range::positive),
                               number_column("kappa_*", efficiency),
                               number_column("gamma_*", field),
                               number_column("q0_avg_C", range::particle_charge, false, false)},
                              "one row per species: material and radius", origin);
    refuse_duplicate_rows(t, {"material", "radius_mm"}, false);
    return t;
}

CsvTable load_pair_parameters(const std::string& path, const std::string& origin) {
    CsvTable t = load_checked(path,
                              {text_column("material_a"),
                               text_column("material_b"),
                               number_column("radius_a_mm", range::positive),
                               number_column("radius_b_mm", range::positive),
                               number_column("kappa_*", efficiency),
                               number_column("gamma_*", field)},
                              "one row per pair of species", origin);
    refuse_duplicate_rows(t, {"material_a", "radius_a_mm", "material_b", "radius_b_mm"}, true);
    return t;
}

CsvTable load_saturation_charges(const std::string& path, const std::string& origin) {
    return load_checked(path,
                        {text_column("cup"),
                         text_column("particle"),
                         number_column("radius_mm", range::positive),
                         number_column("qsat_avg_C", range::finite),
                         number_column("ci95_C", range::non_negative, false, false)},
                        "one row per cup, particle and radius", origin);
}

CsvTable load_sigma_sat_theory(const std::string& path, const std::string& origin) {
    CsvTable t = load_checked(path,
                              {text_column("group"),
                               text_column("row"),
                               number_column("radius_mm", range::positive),
                               number_column("sigma_sat_C_per_m2", range::finite),
                               text_column("same_or_wall")},
                              "one row per group, row and radius", origin);
    for (std::size_t k = 0; k < t.rows(); ++k)
        if (t.text(k, "same_or_wall") != "yes" && t.text(k, "same_or_wall") != "no") t.fail(k, "same_or_wall", "must be yes or no");
    return t;
}

CsvTable load_experiments(const std::string& path, const std::string& origin) {
    return load_checked(path,
                        {text_column("case_id"),
                         text_column("condition"),
                         number_column("bulk_charge_C", range::finite),
                         number_column("ci95_C", range::non_negative)},
                        "one row per sample and condition", origin);
}

}  // namespace tribo::input
