#include "study/verification/verify_tables.h"

#include "dem/contact/damping.h"
#include "verify/convergence.h"
#include "verify/normal_impact.h"
#include "verify/oblique_impact.h"

#include <fmt/format.h>

#include <cmath>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

using namespace tribo::verify;

namespace {
std::string rel_diff(double a, double b) { return b != 0.0 ? sci(std::abs(a - b) / std::abs(b), 2) : "-"; }

const Format e6 = spec_format("{:.6e}"), e9 = spec_format("{:.9e}"), e12 = spec_format("{:.12e}");

// A quantity of CVODE and of the stepper side by side, with their relative difference in text.
void comparison_columns(Table& t) {
    t.columns = {Column("quantity_unit", "quantity"), Column("cvode", "CVODE", e12, sci_format(6)),
                 Column("stepper", "stepper", e12, sci_format(6)), Column("", "rel. diff.").text_only()};
}

void add_row(Table& t, const std::string& name, const std::string& unit, double cvode, double stepper) {
    t.add({differ(name + " [" + unit + "]", name + "_" + unit), cvode, stepper, rel_diff(stepper, cvode)});
}

double chosen_dt(const StepperCollisionInput& c, double dt) { return dt > 0.0 ? dt : largest_safe_dt(c).dt_s; }

std::string dashpot_name(contact::DashpotVelocity v) {
    return v == contact::DashpotVelocity::half_step ? "half-step" : "full-step";
}
}  // namespace

Table pair_parameters_table(const StepperCollisionInput& c) {
    Table t;
    t.title = "Pair parameters (Eqs. 3, 4, 8, 10; beta from e)";
    t.columns = {Column("r_eff_m", "r* [m]", sci_format(4)),       Column("m_eff_kg", "m* [kg]", sci_format(4)),
                 Column("Y_eff_Pa", "Y* [Pa]", sci_format(4)),      Column("G_eff_Pa", "G* [Pa]", sci_format(4)),
                 Column("friction", "mu", fixed_format(3)),         Column("damping_ratio", "beta", fixed_format(5)),
                 Column("restitution", "e", fixed_format(4))};
    const auto& p = c.pair;
    t.add({p.r_eff, p.m_eff, p.Y_eff, p.G_eff, p.friction, p.beta, contact::restitution_from_damping_ratio(p.beta)});
    return t;
}

Table normal_table(const StepperCollisionInput& c0, double dt) {
    StepperCollisionInput c = c0;
    c.tangential_speed = 0.0;
    NormalImpactInput in;
    in.pair = c.pair;
    in.speed = c.normal_speed;
    in.contact_end = c.options.contact_end;
    const NormalImpactResult r = cvode_normal_impact(in);
    c.dt = chosen_dt(c, dt);
    const StepperCollisionResult s = verlet_collision(c);
    Table t;
    t.title = fmt::format("Normal impact: CVODE (rtol 1e-12) against the DEM stepper (dt = {} s, {:.1f} steps per contact, {} dashpot velocity)",
                          sci(c.dt, 4), r.contact_time_s / c.dt, dashpot_name(c.dashpot_velocity));
    comparison_columns(t);
    add_row(t, "delta_max", "m", r.max_overlap_m, s.max_overlap_m);
    add_row(t, "F_max", "N", r.max_force_N, s.max_force_m);
    add_row(t, "t_contact", "s", r.contact_time_s, s.contact_time_s);
    add_row(t, "e_n", "1", r.restitution, s.normal_restitution);
    add_row(t, "dA=pi_r*_delta_max", "m2", r.delta_area_m2, s.delta_area_interp_m2);
    add_row(t, "sum_dA_per_step", "m2", r.area_increment_sum_m2, s.delta_area_sum_m2);
    t.notes.push_back(fmt::format("CVODE took {} steps; the stepper {} steps in contact. The DEM charges with the "
                                  "summed per-step dA (last row).",
                                  r.solver_steps, s.steps_in_contact));
    return t;
}

Table oblique_table(const StepperCollisionInput& c0, double dt) {
    StepperCollisionInput c = c0;
    const ObliqueImpactResult r = cvode_oblique_impact(oblique_input(c));
    c.dt = chosen_dt(c, dt);
    const StepperCollisionResult s = verlet_collision(c);
    Table t;
    t.title = fmt::format("Oblique impact at {:.2f} deg: CVODE against the DEM stepper (dt = {} s)",
                          r.incidence_angle_deg, sci(c.dt, 4));
    comparison_columns(t);
    add_row(t, "delta_max", "m", r.max_overlap_m, s.max_overlap_m);
    add_row(t, "t_contact", "s", r.contact_time_s, s.contact_time_s);
    add_row(t, "e_n", "1", r.normal_restitution, s.normal_restitution);
    add_row(t, "e_t_centre", "1", r.tangential_restitution, s.tangential_restitution);
    add_row(t, "rebound_spin", "rad_s", r.rebound_spin_i, s.rebound_spin_i);
    if (!c.wall) add_row(t, "rebound_spin_partner", "rad_s", r.rebound_spin_j, s.rebound_spin_j);
    add_row(t, "rebound_angle_contact", "deg", r.rebound_angle_contact_deg, s.rebound_angle_contact_deg);
    add_row(t, "dA", "m2", r.delta_area_m2, s.delta_area_sum_m2);
    t.notes.push_back(fmt::format("{} at first touch; {} stick/slip transitions located by CVODE.",
                                  r.starts_sliding ? "sliding" : "sticking", r.stick_slip_transitions));
    if (r.starts_sliding && r.stick_slip_transitions == 0 && c.wall && c.spin_i == 0.0 && c.tangential_speed > 0.0) {
        const double mu = c.pair.friction, e = r.normal_restitution;
        t.notes.push_back(fmt::format("Gross sliding: closed forms e_t = 1 - mu(1+e)/tan(theta) = {:.6f}, "
                                      "spin = (5/2) mu (1+e) v_n / R = {:.6e} rad/s.",
                                      1.0 - mu * (1.0 + e) * c.normal_speed / c.tangential_speed,
                                      2.5 * mu * (1.0 + e) * c.normal_speed / c.radius_i));
    }
    return t;
}

Table convergence_table(const StepperCollisionInput& c0, double dt0, int levels, double phase) {
    StepperCollisionInput c = c0;
    c.phase = phase;
    const CollisionReference ref = cvode_reference(c);
    if (!(dt0 > 0.0)) dt0 = ref.contact_time_s / 10.0;
    const bool oblique = c.tangential_speed != 0.0;
    Table t;
    t.title = fmt::format("Convergence of the DEM stepper ({} dashpot velocity) to CVODE, phase of first touch {:.3f}",
                          dashpot_name(c.dashpot_velocity), phase);
    t.columns = {Column("dt_s", "dt [s]", e12, sci_format(4)),
                 Column("steps_per_contact", "steps/contact", spec_format("{:.6f}"), fixed_format(1))};
    std::vector<std::pair<const char*, const char*>> errors{{"rel_err_delta_max", "err delta_max"},
                                                            {"rel_err_contact_time", "err t_c"},
                                                            {"rel_err_e_n", "err e_n"},
                                                            {"rel_err_sum_dA", "err sum dA"}};
    if (oblique) errors.insert(errors.end(), {{"rel_err_e_t", "err e_t"}, {"rel_err_spin", "err spin"}});
    for (const auto& [name, header] : errors) t.columns.push_back(Column(name, header, e6, sci_format(3)));
    const ConvergenceStudy s = convergence_study(c, dt0, levels, std::min(3, levels));
    for (const ConvergenceLevel& l : s.levels) {
        std::vector<Cell> row{l.dt_s, l.steps_per_contact, l.err_max_overlap, l.err_contact_time, l.err_restitution,
                              l.err_delta_area_sum};
        if (oblique) row.insert(row.end(), {l.err_tangential_restitution, l.err_rebound_spin});
        t.add(std::move(row));
    }
    std::vector<Cell> orders{"observed order", "(fit, 3 finest)", fixed(s.order_max_overlap, 2),
                                    fixed(s.order_contact_time, 2), fixed(s.order_restitution, 2),
                                    fixed(s.order_delta_area_sum, 2)};
    if (oblique) orders.insert(orders.end(), {fixed(s.order_tangential_restitution, 2), fixed(s.order_rebound_spin, 2)});
    t.add_text_row(std::move(orders));
    const SafeTimeStep safe = largest_safe_dt(c);
    t.notes.push_back(fmt::format("Largest dt keeping the summed dA within 1% of CVODE for every phase of first touch "
                                  "(24 phases): {} s = t_c / {:.1f} (worst error there {:.4f}).",
                                  sci(safe.dt_s, 4), safe.contact_time_s / safe.dt_s, safe.worst_error));
    return t;
}

Table timestep_table(const input::MaterialLibrary& lib, const TimestepSettings& s) {
    Table t;
    t.title = fmt::format("Largest safe time step: summed dA within {:.0f}% of CVODE for every phase, r = {:.3f} mm, "
                          "impact speed {} m/s",
                          100 * s.tolerance, s.radius_m * 1e3, s.speed_m_s);
    t.columns = {Column("material", "material"),
                 Column("contact", "contact"),
                 Column("contact_time_s", "t_c [s]", e6, sci_format(3)),
                 Column("safe_dt_half_step_s", "safe dt half-step [s]", e6, sci_format(3)),
                 Column("safe_dt_full_step_s", "safe dt full-step [s]", e6, sci_format(3)),
                 Column("steps_per_contact_full_step", "t_c/dt (full)", spec_format("{:.3f}"), fixed_format(1)),
                 Column("rayleigh_fifth_s", "0.2 T_Rayleigh [s]", e6, sci_format(3))};
    double overall = INFINITY;
    for (const std::string& mat : s.materials) {
        for (const bool wall : {true, false}) {
            CollisionChoice ch;
            ch.particle = mat;
            ch.particle_option = "--materials-list";
            ch.text = s.text;
            ch.radius_mm = s.radius_m * 1e3;
            ch.speed_m_s = s.speed_m_s;
            if (!wall) ch.partner = mat;
            StepperCollisionInput c = make_collision(lib, ch);
            c.dashpot_velocity = contact::DashpotVelocity::half_step;
            const SafeTimeStep half = largest_safe_dt(c, s.tolerance);
            c.dashpot_velocity = contact::DashpotVelocity::full_step_estimate;
            const SafeTimeStep full = largest_safe_dt(c, s.tolerance);
            const model::Material& m = lib.material(mat);
            const double tr = 0.2 * rayleigh_time(s.radius_m, m.density_kg_m3, m.shear_modulus_Pa(), m.poisson_ratio);
            overall = std::min(overall, full.dt_s);
            const std::string kind = wall ? "PW (aluminium)" : "PP (" + mat + ")";
            t.add({mat, differ(kind, wall ? "PW" : "PP"), full.contact_time_s, half.dt_s, full.dt_s,
                   full.contact_time_s / full.dt_s, tr});
        }
    }
    t.notes.push_back(fmt::format("The DEM's default dt must not exceed {} s for these particles (full-step dashpot "
                                  "velocity, the DEM default).",
                                  sci(overall, 3)));
    return t;
}

Table apparatus_rows_table(const input::MaterialLibrary& lib, const std::vector<std::string>& materials,
                           const ApparatusSettings& s) {
    const std::vector<ApparatusRow> rows = apparatus_table(lib, materials, s);
    Table t;
    t.title = fmt::format("Single-contact apparatus: PW drop from {} m onto aluminium at {} deg; PP {:.2f} mm impactor "
                          "dropped {} m onto a free {:.2f} mm target at {} deg",
                          s.pw_drop_height_m, s.pw_plate_angle_deg, s.impactor_radius_m * 1e3, s.pp_drop_height_m,
                          s.target_radius_m * 1e3, s.pp_impact_angle_deg);
    t.columns = {Column("contact", "contact"),
                 Column("material", "material"),
                 Column("radius_m", "r [mm]", e6, fixed_format(2)).scaled_in_text(1e3),
                 Column("partner_radius_m", "", e6).csv_only(),
                 Column("normal_speed_m_s", "v_n [m/s]", e6, fixed_format(3)),
                 Column("tangential_speed_m_s", "", e6).csv_only(),
                 Column("dt_s", "dt [s]", e6, sci_format(3)),
                 Column("delta_max_m", "", e9).csv_only(),
                 Column("dA_cvode_m2", "dA CVODE [m2]", e9, sci_format(4)),
                 Column("dA_stepper_m2", "dA stepper [m2]", e9, sci_format(4)),
                 Column("kappa_ratio_stepper_over_cvode", "kc(step)/kc(CVODE)", spec_format("{:.9f}"), fixed_format(5)),
                 Column("kappa_eq19_cvode", "Eq.19 kc (CVODE)", spec_format("{:.6f}"), fixed_format(1)),
                 Column("kappa_eq19_stepper", "Eq.19 kc (step)", spec_format("{:.6f}"), fixed_format(1))};
    for (const ApparatusRow& r : rows)
        t.add({r.contact, r.material, r.radius_m, r.partner_radius_m, r.normal_speed_m_s, r.tangential_speed_m_s, r.dt_s,
               r.max_overlap_m, r.delta_area_cvode_m2, r.delta_area_stepper_m2, r.kappa_ratio_stepper_over_cvode,
               r.kappa_eq19_cvode, r.kappa_eq19_stepper});
    t.notes.push_back("kappa_c from Eqs. 16-18 is proportional to 1/dA for a measured charge, so the ratio column is "
                      "the factor by which the stepper's dA would bias a kappa_c fitted to it. The PP drop height and "
                      "angle are not published (documented defaults).");
    return t;
}

Table table3_table(const input::MaterialLibrary& lib, const std::string& csv, const ApparatusSettings& s) {
    const std::vector<Table3Row> rows = table3_comparison(lib, csv, s);
    Table t;
    t.title = "Table 3's kappa_c,PP through Eq. 19 (dA = 4 pi r^2 / kappa) against the dA of a same-species collision "
              "at the apparatus impact (CVODE)";
    t.columns = {Column("material", "material"),
                 Column("radius_m", "r [mm]", e6, fixed_format(3)).scaled_in_text(1e3),
                 Column("kappa_pp_min", "").csv_only(),
                 Column("kappa_pp_avg", "kappa_PP avg", Format{}, fixed_format(1)),
                 Column("kappa_pp_max", "").csv_only(),
                 Column("implied_dA_avg_m2", "implied dA [m2]", e6, sci_format(3)),
                 Column("implied_dA_low_m2", "", e6).csv_only(),
                 Column("implied_dA_high_m2", "", e6).csv_only(),
                 Column("", "implied range [m2]").text_only(),
                 Column("computed_dA_m2", "computed dA [m2]", e6, sci_format(3)),
                 Column("computed_over_implied", "computed/implied", spec_format("{:.6f}"), fixed_format(2))};
    double lo = INFINITY, hi = 0.0;
    for (const Table3Row& r : rows) {
        t.add({r.material, r.radius_m, r.kappa_pp_min, r.kappa_pp_avg, r.kappa_pp_max, r.implied_delta_area_avg_m2,
               r.implied_delta_area_range_m2[0], r.implied_delta_area_range_m2[1],
               sci(r.implied_delta_area_range_m2[0], 2) + ".." + sci(r.implied_delta_area_range_m2[1], 2),
               r.computed_delta_area_m2, r.ratio_computed_over_implied});
        lo = std::min(lo, r.ratio_computed_over_implied);
        hi = std::max(hi, r.ratio_computed_over_implied);
    }
    t.notes.push_back(fmt::format("Finding (not a test target): with our documented elastic properties the computed dA "
                                  "is {:.2f} to {:.2f} times the dA that Table 3's kappa_c,PP implies through Eq. 19.",
                                  lo, hi));
    return t;
}

}  // namespace tribo::study
