#include "dem/charging/charging_setup.h"

#include "dem/charging/area_ratio.h"
#include "dem/charging/calibration.h"
#include "input/csv_formats.h"
#include "model/input_error.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

namespace tribo::charging {

namespace {
bool same_radius(double a_mm, double b_mm) { return std::abs(a_mm - b_mm) < 1e-9; }
}  // namespace

std::vector<model::ChargeChannel> load_channels(const model::DemCase& c) {
    const input::CsvTable sp = input::load_species_parameters(c.charging.species_parameters, "charging.species_parameters in " + c.path);
    const std::size_t n = c.species.size();
    // charging.pp_kappa: the tables' kappa_c,PP as published (ratio 1: exact, bits unchanged) or
    // times each species' dA_paper / dA_ours, which the study derives before a run.
    const bool consistent = c.charging.pp_kappa == "area_consistent";
    std::vector<double> self_ratio(n, 1.0);
    for (std::size_t s = 0; consistent && s < n; ++s) {
        const auto it = c.charging.pp_self_area_ratio.find(c.species[s].name);
        if (it == c.charging.pp_self_area_ratio.end() || !(it->second > 0.0))
            throw InputError(c.path, "charging.pp_kappa", c.charging.pp_kappa,
                             "species " + c.species[s].name + " has no area ratio: a study derives them before a run "
                             "(study/calibration/area_consistent_kappa_case.h)");
        self_ratio[s] = it->second;
    }
    std::vector<model::ChargeChannel> channels;
    std::optional<input::CsvTable> pair_table;  // read once, when the first pair needs it
    for (const std::string& name : c.charging.channels) {
        model::ChargeChannel ch;
        ch.name = name;
        ch.species.resize(n);
        ch.pairs.resize(n * n);
        for (std::size_t s = 0; s < n; ++s) {
            const model::SpeciesSpec& spec = c.species[s];
            const double r_mm = spec.radius_m * 1e3;
            std::size_t row = sp.rows();
            for (std::size_t k = 0; k < sp.rows(); ++k)
                if (sp.text(k, "material") == spec.material && same_radius(sp.number(k, "radius_mm"), r_mm)) row = k;
            if (row == sp.rows())
                throw InputError(sp.path(), "material/radius_mm", fmt::format("{}/{}", spec.material, r_mm),
                                 "no charging parameters for this species (needed by " + c.path + ")");
            model::SpeciesCharging& out = ch.species[s];
            // Eq. 16; kappa_c is proportional to 1/dA, so the table's value times dA_paper/dA_ours
            // is the area-consistent one (1: the table as published; exact, bits unchanged).
            // The material's factor on that ratio (model/dem_case.h; absent: 1, bits unchanged).
            const auto factor = c.charging.wall_area_factor.find(spec.material);
            out.kappa_pw = sp.number(row, "kappa_pw_" + name) * c.charging.wall_area_ratio *
                           (factor == c.charging.wall_area_factor.end() ? 1.0 : factor->second);
            out.sigma_sat_pw = epsilon0 * sp.number(row, "gamma_pw_" + name);       // Eq. 13
            out.kappa_pp_self = sp.number(row, "kappa_pp_self_" + name) * self_ratio[s];  // Eq. 18 (x dA_paper/dA_ours)
            out.initial_charge = spec.has_initial_charge ? spec.initial_charge_C : sp.number(row, "q0_avg_C");
        }
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < n; ++b) {
                if (a == b) continue;
                const model::SpeciesSpec &sa = c.species[a], &sb = c.species[b];
                if (sa.material == sb.material && same_radius(sa.radius_m, sb.radius_m)) continue;  // one species twice
                if (c.charging.pair_parameters.empty())
                    throw InputError(c.path, "charging.pair_parameters", "",
                                     fmt::format("the pair {} / {} needs particle-particle parameters", sa.name, sb.name));
                if (!pair_table)
                    pair_table = input::load_pair_parameters(c.charging.pair_parameters, "charging.pair_parameters in " + c.path);
                const input::CsvTable& pp = *pair_table;
                bool found = false;
                for (std::size_t k = 0; k < pp.rows() && !found; ++k) {
                    const bool ab = pp.text(k, "material_a") == sa.material && same_radius(pp.number(k, "radius_a_mm"), sa.radius_m * 1e3) &&
                                    pp.text(k, "material_b") == sb.material && same_radius(pp.number(k, "radius_b_mm"), sb.radius_m * 1e3);
                    const bool ba = pp.text(k, "material_a") == sb.material && same_radius(pp.number(k, "radius_a_mm"), sb.radius_m * 1e3) &&
                                    pp.text(k, "material_b") == sa.material && same_radius(pp.number(k, "radius_b_mm"), sa.radius_m * 1e3);
                    if (!ab && !ba) continue;
                    found = true;
                    model::PairCharging& out = ch.pairs[a * n + b];
                    out.kappa_pp = pp.number(k, "kappa_pp_" + name) * pair_area_ratio(self_ratio[a], self_ratio[b]);  // Eq. 17
                    const double gamma = pp.number(k, "gamma_pp_" + name);                     // Eq. 14, Gamma_ab
                    out.eps0_gamma = epsilon0 * (ab ? gamma : -gamma);                          // Gamma_ba = -Gamma_ab
                }
                if (!found)
                    throw InputError(pp.path(), "pair", fmt::format("{} {} mm / {} {} mm", sa.material, sa.radius_m * 1e3,
                                                                    sb.material, sb.radius_m * 1e3),
                                     "no particle-particle parameters for this pair (needed by " + c.path + ")");
            }
        channels.push_back(ch);
    }
    return channels;
}

}  // namespace tribo::charging
