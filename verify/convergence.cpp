#include "verify/convergence.h"

#include "verify/normal_impact.h"
#include "verify/oblique_impact.h"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace tribo::verify {

namespace {
double rel(double value, double reference) {
    return reference != 0.0 ? std::abs(value - reference) / std::abs(reference) : std::abs(value);
}
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

ObliqueImpactInput oblique_input(const StepperCollisionInput& c) {
    ObliqueImpactInput o;
    o.pair = c.pair;
    o.radius_i = c.radius_i, o.mass_i = c.mass_i;
    o.wall = c.wall, o.radius_j = c.radius_j, o.mass_j = c.mass_j;
    o.normal_speed = c.normal_speed, o.tangential_speed = c.tangential_speed;
    o.spin_i = c.spin_i, o.spin_j = c.spin_j;
    o.options = c.options;
    o.rtol = 1e-12;
    return o;
}

CollisionReference cvode_reference(const StepperCollisionInput& c) {
    const ObliqueImpactResult r = cvode_oblique_impact(oblique_input(c));
    return {r.max_overlap_m, r.contact_time_s, r.normal_restitution, r.tangential_restitution, r.rebound_spin_i,
            r.delta_area_m2, r.rebound_spin_j, r.rebound_angle_contact_deg};
}

double fitted_order(const std::vector<double>& dt, const std::vector<double>& err) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < dt.size(); ++i) {
        if (!(err[i] > 0.0) || !std::isfinite(err[i])) return nan;
        x.push_back(std::log(dt[i]));
        y.push_back(std::log(err[i]));
    }
    if (x.size() < 2) return nan;
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    return c1;
}

ConvergenceStudy convergence_study(const StepperCollisionInput& collision, double dt0, int levels, int fit_levels) {
    if (levels < 2 || fit_levels < 2 || fit_levels > levels) throw std::invalid_argument("convergence: bad level counts");
    ConvergenceStudy s;
    s.reference = cvode_reference(collision);
    const bool oblique = collision.tangential_speed != 0.0;
    StepperCollisionInput c = collision;
    for (int k = 0; k < levels; ++k) {
        c.dt = dt0 / std::pow(2.0, k);
        const StepperCollisionResult r = verlet_collision(c);
        ConvergenceLevel l;
        l.dt_s = c.dt;
        l.steps_per_contact = s.reference.contact_time_s / c.dt;
        l.err_max_overlap = rel(r.max_overlap_m, s.reference.max_overlap_m);
        l.err_contact_time = rel(r.contact_time_s, s.reference.contact_time_s);
        l.err_restitution = rel(r.normal_restitution, s.reference.normal_restitution);
        l.err_delta_area_sum = rel(r.delta_area_sum_m2, s.reference.delta_area_m2);
        l.err_delta_area_interp = rel(r.delta_area_interp_m2, s.reference.delta_area_m2);
        l.err_tangential_restitution = oblique ? rel(r.tangential_restitution, s.reference.tangential_restitution) : nan;
        l.err_rebound_spin = oblique ? rel(r.rebound_spin_i, s.reference.rebound_spin_i) : nan;
        s.levels.push_back(l);
    }
    auto order = [&](double ConvergenceLevel::*field) {
        std::vector<double> dt, err;
        for (int k = levels - fit_levels; k < levels; ++k) {
            dt.push_back(s.levels[k].dt_s);
            err.push_back(s.levels[k].*field);
        }
        return fitted_order(dt, err);
    };
    s.order_max_overlap = order(&ConvergenceLevel::err_max_overlap);
    s.order_contact_time = order(&ConvergenceLevel::err_contact_time);
    s.order_restitution = order(&ConvergenceLevel::err_restitution);
    s.order_delta_area_sum = order(&ConvergenceLevel::err_delta_area_sum);
    s.order_tangential_restitution = oblique ? order(&ConvergenceLevel::err_tangential_restitution) : nan;
    s.order_rebound_spin = oblique ? order(&ConvergenceLevel::err_rebound_spin) : nan;
    return s;
}

double worst_delta_area_error(const StepperCollisionInput& collision, double reference_delta_area, int phases) {
    StepperCollisionInput c = collision;
    double worst = 0.0;
    for (int m = 0; m < phases; ++m) {
        c.phase = (m + 0.5) / phases;
        worst = std::max(worst, rel(verlet_collision(c).delta_area_sum_m2, reference_delta_area));
    }
    return worst;
}

SafeTimeStep largest_safe_dt(const StepperCollisionInput& collision, double tolerance, int phases, int bisections) {
    const CollisionReference ref = cvode_reference(collision);
    StepperCollisionInput c = collision;
    double dt_fail = ref.contact_time_s / 4.0;
    c.dt = dt_fail;
    double err = worst_delta_area_error(c, ref.delta_area_m2, phases);
    if (err <= tolerance) return {dt_fail, err, ref.contact_time_s};
    double dt_pass = dt_fail, err_pass = err;
    for (int k = 0; k < 40; ++k) {
        dt_pass *= 0.5;
        c.dt = dt_pass;
        err_pass = worst_delta_area_error(c, ref.delta_area_m2, phases);
        if (err_pass <= tolerance) break;
        dt_fail = dt_pass;
    }
    if (err_pass > tolerance)
        throw std::runtime_error("largest_safe_dt: no dt down to t_c / 2^42 meets the tolerance on the summed dA");
    for (int b = 0; b < bisections; ++b) {
        c.dt = std::sqrt(dt_pass * dt_fail);
        const double e = worst_delta_area_error(c, ref.delta_area_m2, phases);
        if (e <= tolerance) dt_pass = c.dt, err_pass = e;
        else dt_fail = c.dt;
    }
    return {dt_pass, err_pass, ref.contact_time_s};
}

double rayleigh_time(double radius_m, double density_kg_m3, double shear_modulus_Pa, double poisson_ratio) {
    // Rayleigh-wave time across a sphere (Li, Xu & Thornton 2005, the usual DEM time-step guide).
    return std::numbers::pi * radius_m * std::sqrt(density_kg_m3 / shear_modulus_Pa) / (0.1631 * poisson_ratio + 0.8766);
}

}  // namespace tribo::verify
