#include "verify/validity.h"

#include "dem/contact/hertz_normal.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tribo::verify {

namespace {
bool positive_finite(double v) { return v > 0.0 && std::isfinite(v); }

ValidityProblem problem(Culprit c, std::string text) { return {c, std::move(text)}; }
}  // namespace

CollisionScale collision_scale(const StepperCollisionInput& c) {
    const contact::PairParameters& p = c.pair;
    const double d = contact::hertz_max_overlap(p.m_eff, p.Y_eff, p.r_eff, c.normal_speed);  // undamped closed form
    return {d, 2.9432752 * d / c.normal_speed,  // (4/5) B(2/5, 1/2) delta_max / v
            c.wall ? c.radius_i : std::min(c.radius_i, c.radius_j)};
}

std::optional<ValidityProblem> collision_problem(const StepperCollisionInput& c, const ValidityLimits& limits) {
    const contact::PairParameters& p = c.pair;
    if (!positive_finite(c.radius_i) || (!c.wall && !positive_finite(c.radius_j)))
        return problem(Culprit::radius, "the radii must be positive and finite");
    if (!positive_finite(c.mass_i) || (!c.wall && !positive_finite(c.mass_j)) || !positive_finite(p.m_eff))
        return problem(Culprit::materials, fmt::format("the masses ({} kg, {} kg) must be positive and finite",
                                                       c.mass_i, c.wall ? 0.0 : c.mass_j));
    if (!positive_finite(p.Y_eff) || !positive_finite(p.G_eff))
        return problem(Culprit::materials,
                       fmt::format("the effective moduli Y* = {} Pa, G* = {} Pa must be positive and finite", p.Y_eff, p.G_eff));
    if (!(p.beta >= 0.0) || !std::isfinite(p.beta))
        return problem(Culprit::restitution, fmt::format("the damping ratio {} is not finite and >= 0", p.beta));
    if (!(p.friction >= 0.0) || !std::isfinite(p.friction))
        return problem(Culprit::friction, fmt::format("the friction coefficient {} is not finite and >= 0", p.friction));
    if (!positive_finite(c.normal_speed))
        return problem(Culprit::normal_speed,
                       fmt::format("the normal approach speed {} m/s must be positive and finite", c.normal_speed));
    if (!std::isfinite(c.tangential_speed))
        return problem(Culprit::tangential_speed, "the tangential speed must be finite");
    if (!std::isfinite(c.spin_i) || !std::isfinite(c.spin_j)) return problem(Culprit::spin, "the spins must be finite");

    const CollisionScale s = collision_scale(c);
    const double ratio = s.max_overlap_m / s.smallest_radius_m;
    if (!std::isfinite(s.max_overlap_m) || ratio > limits.max_overlap_over_radius)
        return problem(Culprit::normal_speed,
                       fmt::format("gives a largest overlap of {:.3g} m = {:.3g} R (R = {:.3g} m); Hertz (Eq. 2) holds "
                                   "only for delta_max / R <= {} (contact radius small against the radius): "
                                   "lower the speed or use stiffer, lighter materials",
                                   s.max_overlap_m, ratio, s.smallest_radius_m, limits.max_overlap_over_radius));
    if (s.max_overlap_m < limits.min_overlap_m)
        return problem(Culprit::normal_speed,
                       fmt::format("gives a largest overlap of {:.3g} m, below {} m, where a continuum overlap has "
                                   "no meaning: raise the speed or use softer, heavier materials",
                                   s.max_overlap_m, limits.min_overlap_m));
    if (ratio < limits.min_overlap_over_radius)
        return problem(Culprit::normal_speed,
                       fmt::format("gives a largest overlap of {:.3g} R, below the {} R that positions of size R "
                                   "resolve to the reference's accuracy: raise the speed",
                                   ratio, limits.min_overlap_over_radius));
    if (std::abs(c.tangential_speed) > limits.max_surface_speed_m_s)
        return problem(Culprit::tangential_speed,
                       fmt::format("gives a tangential speed of {} m/s, above the {} m/s a quasi-static contact model "
                                   "(Hertz-Mindlin) can mean",
                                   c.tangential_speed, limits.max_surface_speed_m_s));
    const double surface_i = std::abs(c.spin_i) * c.radius_i, surface_j = c.wall ? 0.0 : std::abs(c.spin_j) * c.radius_j;
    if (std::max(surface_i, surface_j) > limits.max_surface_speed_m_s)
        return problem(Culprit::spin, fmt::format("gives a surface speed |omega| R of {} m/s, above the {} m/s a "
                                                  "quasi-static contact model (Hertz-Mindlin) can mean",
                                                  std::max(surface_i, surface_j), limits.max_surface_speed_m_s));
    return std::nullopt;
}

std::optional<ValidityProblem> time_step_problem(const StepperCollisionInput& c, double dt, const ValidityLimits& limits) {
    if (!positive_finite(dt)) return problem(Culprit::time_step, "the time step must be positive and finite [s]");
    const double steps = collision_scale(c).contact_time_s / dt;
    if (steps < limits.min_steps_per_contact)
        return problem(Culprit::time_step,
                       fmt::format("gives {:.3g} steps per contact (t_c ~ {:.3g} s); the stepper needs at least {}",
                                   steps, collision_scale(c).contact_time_s, limits.min_steps_per_contact));
    if (steps > limits.max_steps_per_contact)
        return problem(Culprit::time_step,
                       fmt::format("gives {:.3g} steps per contact (t_c ~ {:.3g} s), more than the {:.0e} the "
                                   "stepper's step budget allows",
                                   steps, collision_scale(c).contact_time_s, limits.max_steps_per_contact));
    return std::nullopt;
}

}  // namespace tribo::verify
