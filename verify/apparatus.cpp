#include "verify/apparatus.h"

#include "cases/csv_table.h"
#include "model/input_error.h"
#include "cases/material_library.h"
#include "verify/convergence.h"
#include "verify/oblique_impact.h"

#include "dem/contact/options.h"
#include "dem/contact/pair_parameters.h"

#include <cmath>
#include <numbers>

namespace tribo::verify {

using namespace tribo::contact;

namespace {

double surface(double r) { return 4.0 * std::numbers::pi * r * r; }

ApparatusRow run_row(const std::string& kind, const std::string& material, double radius, double partner_radius,
                     const StepperCollisionInput& base, const ApparatusSettings& s) {
    StepperCollisionInput c = base;
    c.options = s.options;
    c.dashpot_velocity = s.dashpot_velocity;
    const CollisionReference ref = cvode_reference(c);
    c.dt = s.dt_s > 0.0 ? s.dt_s : largest_safe_dt(c).dt_s;
    c.phase = 0.5;
    const StepperCollisionResult st = verlet_collision(c);
    ApparatusRow row;
    row.contact = kind;
    row.material = material;
    row.radius_m = radius;
    row.partner_radius_m = partner_radius;
    row.normal_speed_m_s = c.normal_speed;
    row.tangential_speed_m_s = c.tangential_speed;
    row.dt_s = c.dt;
    row.max_overlap_m = ref.max_overlap_m;
    row.delta_area_cvode_m2 = ref.delta_area_m2;
    row.delta_area_stepper_m2 = st.delta_area_sum_m2;
    row.kappa_ratio_stepper_over_cvode = ref.delta_area_m2 / st.delta_area_sum_m2;  // kappa ~ 1/dA (Eqs. 16-18)
    row.kappa_eq19_cvode = surface(radius) / ref.delta_area_m2;                      // Eq. 19
    row.kappa_eq19_stepper = surface(radius) / st.delta_area_sum_m2;                 // Eq. 19
    return row;
}

StepperCollisionInput wall_drop(const cases::MaterialLibrary& lib, const std::string& mat, double r,
                                const ApparatusSettings& s) {
    const model::Material& m = lib.material(mat);
    const auto pp = lib.pair(mat, "Aluminium");
    StepperCollisionInput c;
    c.pair = particle_wall(m, r, lib.material("Aluminium"), pp.friction, pp.restitution);
    c.radius_i = r, c.mass_i = sphere_mass(r, m.density_kg_m3);
    c.wall = true;
    const double v = std::sqrt(2.0 * s.gravity_m_s2 * s.pw_drop_height_m);  // free fall from rest
    const double a = s.pw_plate_angle_deg * std::numbers::pi / 180.0;      // plate inclination = incidence angle
    c.normal_speed = v * std::cos(a);
    c.tangential_speed = v * std::sin(a);
    return c;
}

StepperCollisionInput particle_drop(const cases::MaterialLibrary& lib, const std::string& mat, double r_i, double r_j,
                                    const ApparatusSettings& s) {
    const model::Material& m = lib.material(mat);
    const auto pp = lib.pair(mat, mat);
    StepperCollisionInput c;
    c.pair = particle_pair(m, r_i, m, r_j, pp.friction, pp.restitution);
    c.radius_i = r_i, c.mass_i = sphere_mass(r_i, m.density_kg_m3);
    c.wall = false;
    c.radius_j = r_j, c.mass_j = sphere_mass(r_j, m.density_kg_m3);
    const double v = std::sqrt(2.0 * s.gravity_m_s2 * s.pp_drop_height_m);
    const double a = s.pp_impact_angle_deg * std::numbers::pi / 180.0;
    c.normal_speed = v * std::cos(a);
    c.tangential_speed = v * std::sin(a);
    return c;
}

}  // namespace

std::vector<ApparatusRow> apparatus_table(const cases::MaterialLibrary& lib, const std::vector<std::string>& materials,
                                          const ApparatusSettings& s) {
    std::vector<ApparatusRow> rows;
    for (const std::string& mat : materials) {
        for (double r : s.pw_radii_m) rows.push_back(run_row("PW", mat, r, 0.0, wall_drop(lib, mat, r, s), s));
        rows.push_back(run_row("PP", mat, s.target_radius_m, s.impactor_radius_m,
                               particle_drop(lib, mat, s.impactor_radius_m, s.target_radius_m, s), s));
    }
    return rows;
}

std::vector<Table3Row> table3_comparison(const cases::MaterialLibrary& lib, const std::string& csv_path,
                                         const ApparatusSettings& s) {
    const cases::CsvTable t = cases::CsvTable::load(csv_path);
    std::vector<Table3Row> rows;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        Table3Row r;
        r.material = t.text(k, "material");
        r.radius_m = t.number(k, "radius_mm") * 1e-3;
        r.kappa_pp_min = t.number(k, "kappa_pp_self_min");
        r.kappa_pp_avg = t.number(k, "kappa_pp_self_avg");
        r.kappa_pp_max = t.number(k, "kappa_pp_self_max");
        const double S = surface(r.radius_m);
        r.implied_delta_area_avg_m2 = S / r.kappa_pp_avg;  // Eq. 19
        r.implied_delta_area_range_m2[0] = S / r.kappa_pp_max;
        r.implied_delta_area_range_m2[1] = S / r.kappa_pp_min;
        StepperCollisionInput c = particle_drop(lib, r.material, r.radius_m, r.radius_m, s);
        c.options = s.options;
        r.computed_delta_area_m2 = cvode_reference(c).delta_area_m2;
        r.ratio_computed_over_implied = r.computed_delta_area_m2 / r.implied_delta_area_avg_m2;
        rows.push_back(r);
    }
    return rows;
}

}  // namespace tribo::verify
