#pragma once
// What a single collision of verify/ can mean at all: every number finite, and the collision
// inside the range where the Hertz-Mindlin model and both integrators (CVODE, the DEM stepper)
// say something. Checked before any integration, so that a bad input is refused with the
// quantity at fault instead of hanging, printing nonsense or failing deep inside CVODE.
#include "verify/verlet_collision.h"

#include <optional>
#include <string>

namespace tribo::verify {

// The bounds, each with its reason.
struct ValidityLimits {
    // Hertz (Eq. 2) assumes a contact radius a = sqrt(r* delta) small against the radii (the
    // half-space solution; Johnson, Contact Mechanics, 1985, ch. 4); delta_max / R <= 0.05 keeps
    // a / R <= 0.22 even on a wall.
    double max_overlap_over_radius = 0.05;
    // Both integrators carry positions of size R, so an overlap is resolved to about
    // rtol * R in CVODE (rtol 1e-12) and 2.2e-16 * R in the stepper: delta_max / R >= 1e-6 keeps
    // CVODE's overlap within 1e-6 relative.
    double min_overlap_over_radius = 1e-6;
    // A continuum overlap below a nanometre (a few atomic spacings) has no physical meaning.
    double min_overlap_m = 1e-9;
    // The stepper resolves a contact only with at least 10 steps in it (the coarsest level of
    // the convergence study, t_c / 10) ...
    double min_steps_per_contact = 10.0;
    // ... and stops after 1e8 steps (verlet_collision.cpp); 1e7 per contact stays well inside.
    double max_steps_per_contact = 1e7;
    // Hertz-Mindlin is quasi-static: sliding and surface speeds far below the solids' elastic
    // wave speeds (Johnson, Contact Mechanics, 1985, ch. 11), which stay under about 12 km/s for
    // any solid (diamond) and under 2 km/s for polymers; 1000 m/s bounds the tangential speed and
    // each sphere's surface speed |omega| R.
    double max_surface_speed_m_s = 1000.0;
};

// The input a problem is blamed on, for the caller to name its option.
enum class Culprit { materials, radius, normal_speed, tangential_speed, spin, restitution, friction, time_step };

struct ValidityProblem {
    Culprit culprit;
    std::string problem;  // what is wrong, with the numbers
};

// Undamped Hertz estimates of the collision's scale, the quantities the bounds are on.
struct CollisionScale {
    double max_overlap_m;   // (15 m* v_n^2 / (16 Y* sqrt(r*)))^(2/5): an upper bound with damping
    double contact_time_s;  // (4/5) B(2/5, 1/2) delta_max / v_n = 2.9432752 delta_max / v_n
    double smallest_radius_m;
};
CollisionScale collision_scale(const StepperCollisionInput& c);

// The first problem of the collision's physical inputs (materials, radii, speeds, spins,
// restitution, friction), or none. The time step is not looked at.
std::optional<ValidityProblem> collision_problem(const StepperCollisionInput& c, const ValidityLimits& limits = {});

// The problem of a stepper time step dt for this collision, or none.
std::optional<ValidityProblem> time_step_problem(const StepperCollisionInput& c, double dt,
                                                 const ValidityLimits& limits = {});

}  // namespace tribo::verify
