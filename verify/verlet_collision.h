#pragma once
// The same single collisions as normal_impact.h and oblique_impact.h, stepped by the DEM's own
// velocity Verlet (Fig. 1) and contact step (dem/engine/contact_step.h) at a fixed time step.
// No gravity: the exact moment of first touch is known, t_0 = phase * dt, so the impact's phase
// relative to the step grid is a controlled input.
#include "dem/contact/options.h"
#include "dem/contact/pair_parameters.h"

#include <array>
#include <optional>
#include <vector>

namespace tribo::verify {

struct StepperCollisionInput {
    contact::PairParameters pair;
    double radius_i = 0.0, mass_i = 0.0;
    bool wall = true;
    double radius_j = 0.0, mass_j = 0.0;
    // Relative velocity of i's centre with respect to j's at first touch, in the plane of
    // incidence: the normal is +z (from j or the wall to i), the tangent +x.
    double normal_speed = 1.0;      // approach speed, -V.z [m/s]
    double tangential_speed = 0.0;  // V.x [m/s]
    double spin_i = 0.0, spin_j = 0.0;  // initial spins about +y [rad/s]; +spin moves i's contact point along -x
    // Velocity (x, z) of sphere j [m/s]; i then moves at j's velocity plus the relative one. Unset:
    // the centre of mass rests. Only the relative motion enters the contact (no gravity), so this
    // changes the bodies' own rebound velocities, not the contact's outputs. Not for a wall.
    std::optional<std::array<double, 2>> partner_velocity;
    double dt = 1e-6;               // [s]
    double phase = 0.5;             // first touch at phase * dt, 0 <= phase < 1
    contact::ContactOptions options;
    contact::DashpotVelocity dashpot_velocity = contact::DashpotVelocity::full_step_estimate;
    bool keep_samples = false;
};

struct StepSample {
    double t_s, overlap_m, normal_force_N;
};

struct StepperCollisionResult {
    double max_overlap_sampled_m = 0.0;  // largest overlap at a step
    double max_overlap_m = 0.0;          // vertex of the parabola through the three samples around it
    double max_force_m = 0.0;            // likewise for the total normal force [N]
    double contact_time_s = 0.0;         // from linear interpolation of the overlap's zero crossings
    double normal_restitution = 0.0;
    double tangential_restitution = 0.0;
    double rebound_spin_i = 0.0;         // about y [rad/s]
    double rebound_spin_j = 0.0;
    double rebound_angle_contact_deg = 0.0;
    double delta_area_sum_m2 = 0.0;      // sum over steps of dA = max(0, A(t+dt) - A(t)): what the DEM charges with
    double delta_area_interp_m2 = 0.0;   // pi r* max_overlap_m
    long steps_in_contact = 0;
    double relative_velocity_after[3] = {0, 0, 0};  // v_i - v_j after the contact [m/s]
    double velocity_i_after[3] = {0, 0, 0};         // v_i after the contact [m/s]
    std::vector<StepSample> samples;
};

StepperCollisionResult verlet_collision(const StepperCollisionInput& in);

}  // namespace tribo::verify
