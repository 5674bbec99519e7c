#include "dem/run/charger_setup.h"

#include "verify/convergence.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace tribo::run {

ChargerModel build_charger(const cases::DemCase& c, const cases::MaterialLibrary& lib) {
    ChargerModel m;
    const contact::Material& wall = lib.material(c.charger.wall_material);
    for (const cases::SpeciesSpec& s : c.species) {
        const contact::Material& mat = lib.material(s.material);
        engine::Species sp;
        sp.name = s.name;
        sp.material = s.material;
        sp.radius_m = s.radius_m;
        sp.mass_kg = contact::sphere_mass(s.radius_m, mat.density_kg_m3);
        sp.inertia_kg_m2 = contact::sphere_inertia(sp.mass_kg, s.radius_m);
        m.species.push_back(sp);
        m.species_material.push_back(mat);
    }
    const std::size_t n = c.species.size();
    m.pair_table.resize(n * n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& si = c.species[i];
        const auto pw = lib.pair(si.material, c.charger.wall_material);
        m.wall_table.push_back(contact::particle_wall(lib.material(si.material), si.radius_m, wall, pw.friction, pw.restitution));
        for (std::size_t j = 0; j < n; ++j) {
            const auto& sj = c.species[j];
            const auto pp = lib.pair(si.material, sj.material);
            m.pair_table[i * n + j] = contact::particle_pair(lib.material(si.material), si.radius_m,
                                                             lib.material(sj.material), sj.radius_m, pp.friction,
                                                             pp.restitution);
        }
    }
    const cases::ChargerSpec& ch = c.charger;
    m.tube_radius = ch.tube_inner_diameter_m / 2;
    m.z_inlet = ch.baffle_height_m + ch.inlet_height_above_baffle_m;
    m.z_top = m.z_inlet + ch.collar_height_above_inlet_m;
    m.z_exit = -ch.tube_length_below_baffle_m;
    m.walls.tube.emplace(m.tube_radius, m.z_exit, m.z_top);  // tube and collar: one aluminium cylinder
    if (ch.baffle) {
        geometry::HelicoidBaffleParams b;
        b.twist = ch.pitch_angle_deg * std::numbers::pi / 180.0;
        b.radius = m.tube_radius;
        b.height = ch.baffle_height_m;
        b.thickness = ch.baffle_thickness_m;
        m.walls.baffle.emplace(b);
    }
    return m;
}

double round_down_significant(double x, int digits) {
    if (!(x > 0.0) || !std::isfinite(x)) return x;
    const double unit = std::pow(10.0, std::floor(std::log10(x)) - (digits - 1));
    return std::floor(x / unit) * unit;
}

TimeStepChoice default_time_step(const ChargerModel& m, double v, const contact::ContactOptions& options,
                                 contact::DashpotVelocity dashpot_velocity) {
    TimeStepChoice t;
    t.rayleigh_limit_s = INFINITY;
    t.contact_limit_s = INFINITY;
    std::string rayleigh_who, contact_who;
    const std::size_t n = m.species.size();
    for (std::size_t i = 0; i < n; ++i) {
        const contact::Material& mat = m.species_material[i];
        const double tr = 0.2 * verify::rayleigh_time(m.species[i].radius_m, mat.density_kg_m3, mat.shear_modulus_Pa(),
                                                      mat.poisson_ratio);
        if (tr < t.rayleigh_limit_s) t.rayleigh_limit_s = tr, rayleigh_who = m.species[i].name;
    }
    auto collision = [&](const contact::PairParameters& p, const engine::Species& a, const engine::Species* b) {
        verify::StepperCollisionInput c;
        c.pair = p;
        c.radius_i = a.radius_m;
        c.mass_i = a.mass_kg;
        c.wall = b == nullptr;
        if (b) {
            c.radius_j = b->radius_m;
            c.mass_j = b->mass_kg;
        }
        c.normal_speed = v;
        c.options = options;
        c.dashpot_velocity = dashpot_velocity;
        return verify::largest_safe_dt(c).dt_s;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const double dw = collision(m.wall_table[i], m.species[i], nullptr);
        if (dw < t.contact_limit_s) t.contact_limit_s = dw, contact_who = m.species[i].name + " on the wall";
        for (std::size_t j = i; j < n; ++j) {
            const double dp = collision(m.pair_table[i * n + j], m.species[i], &m.species[j]);
            if (dp < t.contact_limit_s) t.contact_limit_s = dp, contact_who = m.species[i].name + " on " + m.species[j].name;
        }
    }
    if (t.contact_limit_s <= t.rayleigh_limit_s) {
        t.dt_s = t.contact_limit_s;
        t.binding = fmt::format("the 1% contact-area rule (verify) for {} at {} m/s", contact_who, v);
    } else {
        t.dt_s = t.rayleigh_limit_s;
        t.binding = fmt::format("0.2 Rayleigh time of {}", rayleigh_who);
    }
    t.dt_s = round_down_significant(t.dt_s, 4);
    return t;
}

}  // namespace tribo::run
