#include "verify/apparatus.h"

#include "input/csv_table.h"
#include "input/material_library.h"
#include "model/input_error.h"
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

// The settings' fixed-dt apparatus drops as generalised collisions.
StepperCollisionInput wall_drop(const input::MaterialLibrary& lib, const std::string& mat, double r,
                                const ApparatusSettings& s) {
    return wall_drop_collision(lib, {mat, "Aluminium", r, s.pw_drop_height_m, s.pw_plate_angle_deg}, s);
}

StepperCollisionInput particle_drop(const input::MaterialLibrary& lib, const std::string& mat, double r_i, double r_j,
                                    const ApparatusSettings& s) {
    return particle_impact_collision(lib, {mat, mat, r_i, r_j, s.pp_drop_height_m, s.pp_impact_angle_deg}, s);
}

// Free fall from rest through h: v = sqrt(2 g h), split along the contact normal at `angle_deg`.
void set_impact(StepperCollisionInput& c, double g, double h, double angle_deg) {
    const double v = std::sqrt(2.0 * g * h);
    const double a = angle_deg * std::numbers::pi / 180.0;
    c.normal_speed = v * std::cos(a);
    c.tangential_speed = v * std::sin(a);
}

}  // namespace

StepperCollisionInput wall_drop_collision(const input::MaterialLibrary& lib, const WallDrop& d, const ApparatusSettings& s) {
    const model::Material& m = lib.material(d.material);
    const auto pp = lib.pair(d.material, d.wall_material);
    StepperCollisionInput c;
    c.pair = particle_wall(m, d.radius_m, lib.material(d.wall_material), pp.friction, pp.restitution);
    c.radius_i = d.radius_m, c.mass_i = sphere_mass(d.radius_m, m.density_kg_m3);
    c.wall = true;
    set_impact(c, s.gravity_m_s2, d.drop_height_m, d.plate_angle_deg);  // plate inclination = incidence angle
    c.options = s.options;
    c.dashpot_velocity = s.dashpot_velocity;
    return c;
}

StepperCollisionInput particle_impact_collision(const input::MaterialLibrary& lib, const ParticleImpact& d,
                                                const ApparatusSettings& s) {
    const model::Material& mi = lib.material(d.impactor_material);
    const model::Material& mj = lib.material(d.target_material);
    const auto pp = lib.pair(d.impactor_material, d.target_material);
    StepperCollisionInput c;
    c.pair = particle_pair(mi, d.impactor_radius_m, mj, d.target_radius_m, pp.friction, pp.restitution);
    c.radius_i = d.impactor_radius_m, c.mass_i = sphere_mass(d.impactor_radius_m, mi.density_kg_m3);
    c.wall = false;
    c.radius_j = d.target_radius_m, c.mass_j = sphere_mass(d.target_radius_m, mj.density_kg_m3);
    set_impact(c, s.gravity_m_s2, d.drop_height_m, d.impact_angle_deg);
    c.options = s.options;
    c.dashpot_velocity = s.dashpot_velocity;
    return c;
}

ContactAreas contact_areas(const StepperCollisionInput& collision, const ApparatusSettings& s, bool with_stepper) {
    ContactAreas a;
    a.cvode_m2 = cvode_reference(collision).delta_area_m2;
    if (!with_stepper) return a;
    StepperCollisionInput c = collision;
    c.dt = s.dt_s > 0.0 ? s.dt_s : largest_safe_dt(c).dt_s;
    c.phase = 0.5;
    a.dt_s = c.dt;
    a.stepper_m2 = verlet_collision(c).delta_area_sum_m2;
    return a;
}

std::vector<ApparatusRow> apparatus_table(const input::MaterialLibrary& lib, const std::vector<std::string>& materials,
                                          const ApparatusSettings& s) {
    std::vector<ApparatusRow> rows;
    for (const std::string& mat : materials) {
        for (double r : s.pw_radii_m) rows.push_back(run_row("PW", mat, r, 0.0, wall_drop(lib, mat, r, s), s));
        rows.push_back(run_row("PP", mat, s.target_radius_m, s.impactor_radius_m,
                               particle_drop(lib, mat, s.impactor_radius_m, s.target_radius_m, s), s));
    }
    return rows;
}

std::vector<Table3Row> table3_comparison(const input::MaterialLibrary& lib, const std::string& csv_path,
                                         const ApparatusSettings& s) {
    const input::CsvTable t = input::CsvTable::load(csv_path);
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
