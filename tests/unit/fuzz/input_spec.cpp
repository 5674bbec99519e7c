#include "input_spec.h"

#include <cmath>

namespace tribo::fuzz {

namespace {
NumberDomain positive() { return {0.0, 1e308, true, false}; }
NumberDomain non_negative() { return {0.0, 1e308, false, false}; }
NumberDomain any_finite() { return {}; }
NumberDomain range(double lo, bool lo_open, double hi, bool hi_open) { return {lo, hi, lo_open, hi_open}; }
NumberDomain whole(double lo, double hi) {
    NumberDomain d{lo, hi, false, false};
    d.whole = true;
    return d;
}
bool starts(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }
}  // namespace

bool NumberDomain::contains(double v) const {
    if (std::isnan(v)) return false;
    if (std::isinf(v)) return inf_ok && v > 0;
    if (v < lo || (lo_open && v == lo) || v > hi || (hi_open && v == hi)) return false;
    if (whole && v != std::floor(v)) return false;
    if (nonzero && v == 0.0) return false;
    return true;
}

const char* name_of(InputFile f) {
    switch (f) {
        case InputFile::case_file: return "case";
        case InputFile::materials: return "materials";
        case InputFile::species_params: return "species_params";
        case InputFile::pair_params: return "pair_params";
        case InputFile::contact_stats: return "contact_stats";
        case InputFile::particles: return "particles";
        case InputFile::dA_distribution: return "dA_distribution";
    }
    return "?";
}

std::optional<NumberDomain> number_domain(InputFile f, const std::string& key) {
    switch (f) {
        case InputFile::case_file: {
            // The seed feeds a 64-bit generator; counts are capped at 1e7 by the loader.
            if (key == "seed") return whole(0.0, 1.8446744073709552e19);
            if (key == "count") return whole(0.0, 1e7);
            if (key == "initial_charge_C") return any_finite();
            if (key == "pitch_angle_deg") { NumberDomain d; d.nonzero = true; return d; }
            // The fuzz case keeps the default geometry: a 19 mm tube and a 1 mm baffle leave a
            // 9 mm channel, so a radius must lie below 4.5 mm, a thickness below the 9.5 mm tube
            // radius, and the tube must stay wider than 2 (2 r) + t = 7.36 mm for r = 1.59 mm.
            if (key == "radius_mm") return range(0.0, true, 4.5, true);
            if (key == "baffle_thickness_mm") return range(0.0, true, 9.5, true);
            if (key == "tube_inner_diameter_mm") return range(7.36, true, 1e308, false);
            if (key == "tube_length_below_baffle_mm" || key == "collar_height_above_inlet_mm" || key == "inlet_speed_m_s" ||
                key == "dt_s")  // dt_s = 0: the default rule
                return non_negative();
            // The feed's slab (at most the collar), spread and region fraction (at most 0.35), the
            // hold-up target (0 outside holdup mode): the bounds that depend on other keys are
            // "either outcome" inside these domains.
            if (key == "inlet_lateral_speed_m_s" || key == "stream_height_mm") return non_negative();
            if (key == "region_solid_fraction") return positive();
            if (key == "target_holdup") return whole(0.0, 1e7);
            if (key == "force_update_steps") return whole(1.0, 9.2e18);  // a step count held in a long
            if (key == "vtk_every_steps") return whole(0.0, 9.2e18);
            if (key == "baffle_height_mm" || key == "inlet_height_above_baffle_mm" || key == "rate_per_s" ||
                key == "near_field_cutoff_mm" || key == "max_time_s" || key == "holdup_interval_s" ||
                key == "impact_speed_bound_m_s" || key == "stall_time_s")
                return positive();
            return std::nullopt;
        }
        case InputFile::materials: {
            if (key == "youngs_modulus_Pa") { NumberDomain d = positive(); d.inf_ok = true; return d; }
            if (key == "poisson_ratio") return range(-1.0, true, 0.5, true);
            if (key == "density_kg_m3") return positive();
            if (key == "friction") return non_negative();
            if (key == "restitution") return range(0.0, true, 1.0, false);
            return std::nullopt;
        }
        case InputFile::species_params:
        case InputFile::pair_params:
            // Radii and charging efficiencies are positive or zero quantities; the saturation
            // parameters gamma and the initial charge carry a sign.
            if (starts(key, "radius")) return positive();
            if (starts(key, "kappa")) return non_negative();
            if (starts(key, "gamma") || key == "q0_avg_C") return any_finite();
            return std::nullopt;
        case InputFile::contact_stats: {
            if (key == "t_since_entry_lo_s" || key == "exposure_particle_s") return non_negative();
            if (key == "t_since_entry_hi_s") { NumberDomain d = positive(); d.inf_ok = true; return d; }  // inf: all times
            if (key == "events") return whole(0.0, 1e308);
            if (key == "rate_per_s" || starts(key, "dA_")) {
                NumberDomain d = non_negative();
                d.empty_ok = true;  // no events in the bin: no rate quantiles (written empty)
                return d;
            }
            return std::nullopt;
        }
        case InputFile::particles: {
            if (key == "id" || key == "n_pw_contacts" || key == "n_pp_contacts") return whole(0.0, 1e308);
            NumberDomain d;
            d.empty_ok = key != "t_insert_s";  // empty for a particle still inside at the end
            if (key == "t_insert_s" || key == "t_exit_s" || starts(key, "dA_") || key == "max_impact_speed_m_s") {
                d.lo = 0.0;
                return d;
            }
            if (key == "residence_s") {
                d.lo = 0.0;
                d.lo_open = true;
                return d;
            }
            if (starts(key, "q_exit_")) return d;
            return std::nullopt;
        }
        case InputFile::dA_distribution: {
            if (key == "events") return whole(0.0, 1e308);
            if (key == "level") return range(0.0, false, 1.0, false);
            if (key == "dA_m2") return non_negative();
            return std::nullopt;
        }
    }
    return std::nullopt;
}

bool required_key(InputFile f, const std::string& table, const std::string& key) {
    if (f == InputFile::case_file) {
        if (table == "case") return key == "name" || key == "seed";
        if (starts(table, "species[")) return key == "material" || key == "radius_mm" || key == "count";
        if (table == "charging") return key == "species_parameters";
        return false;
    }
    if (f == InputFile::materials) {
        if (starts(table, "material.")) return key != "friction" && key != "source";
        // A pair needs its materials and a restitution; without its own friction the min rule
        // applies, and every material of cases/materials.toml does not give one.
        if (starts(table, "pair[")) return key == "materials" || key == "restitution";
    }
    return false;
}

}  // namespace tribo::fuzz
