#include "verify/time_step.h"

#include "verify/convergence.h"

#include <fmt/format.h>

#include <cmath>

namespace tribo::verify {

double round_down_significant(double x, int digits) {
    if (!(x > 0.0) || !std::isfinite(x)) return x;
    const double unit = std::pow(10.0, std::floor(std::log10(x)) - (digits - 1));
    return std::floor(x / unit) * unit;
}

TimeStepChoice default_time_step(const run::ChargerModel& m, double v, const contact::ContactOptions& options,
                                 contact::DashpotVelocity dashpot_velocity) {
    TimeStepChoice t;
    t.rayleigh_limit_s = INFINITY;
    t.contact_limit_s = INFINITY;
    std::string rayleigh_who, contact_who;
    const std::size_t n = m.species.size();
    for (std::size_t i = 0; i < n; ++i) {
        const model::Material& mat = m.species_material[i];
        const double tr = 0.2 * rayleigh_time(m.species[i].radius_m, mat.density_kg_m3, mat.shear_modulus_Pa(),
                                                      mat.poisson_ratio);
        if (tr < t.rayleigh_limit_s) t.rayleigh_limit_s = tr, rayleigh_who = m.species[i].name;
    }
    auto collision = [&](const contact::PairParameters& p, const model::Species& a, const model::Species* b) {
        StepperCollisionInput c;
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
        return largest_safe_dt(c).dt_s;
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

}  // namespace tribo::verify
