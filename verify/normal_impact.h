#pragma once
// Normal impact of two spheres, or of a sphere on a wall, integrated by CVODE.
//
// Mathematics. With the overlap delta >= 0 and the effective mass m* (Eq. 8):
//     m* d2delta/dt2 = -F_n^h(delta) - c_n(delta) ddelta/dt,
//     F_n^h = (4/3) Y* sqrt(r*) delta^(3/2)                        (Eq. 2)
//     c_n   = 2 sqrt(5/6) beta sqrt(m* S_n),  S_n = 2 Y* sqrt(r* delta)   (Eq. 7)
// from delta(0) = 0, ddelta/dt(0) = v (the approach speed). Roots located by CVODE:
//     ddelta/dt = 0   (maximum compression)
//     dF/dt = 0       (largest total normal force)
//     delta = 0       (separation; the default end of contact)
//     F_n^h + F_d = 0 (separation under the "no tension" rule)
// Reference: undamped, delta_max = (15 m* v^2 / (16 Y* sqrt(r*)))^(2/5) and
// t_c = (4/5) B(2/5, 1/2) delta_max / v; damped with the zero-overlap end, e_n = e exactly
// (Antypov & Elliott 2011).
// An independent oracle on purpose: this right-hand side is written from Eqs. 2 and 7 with the
// closed forms in Y*, r* and delta (hertz_normal.h, damping.h), not with the DEM's contact law
// (dem/contact/law.h, its coefficient form over lanes), so that agreeing with it means something.
#include "dem/contact/options.h"
#include "dem/contact/pair_parameters.h"

#include <string>
#include <vector>

namespace tribo::verify {

struct NormalImpactInput {
    contact::PairParameters pair;
    double speed = 1.0;  // approach speed [m/s]
    contact::ContactEnd contact_end = contact::ContactEnd::zero_overlap;
    double rtol = 1e-12;
    bool keep_trajectory = false;
};

struct TrajectoryPoint {
    double t_s, overlap_m, overlap_rate_m_s, normal_force_N;
};

struct NormalImpactResult {
    double max_overlap_m = 0.0;
    double time_of_max_overlap_s = 0.0;
    double max_force_N = 0.0;           // largest total normal force (Hertz + dashpot)
    double contact_time_s = 0.0;
    double restitution = 0.0;           // rebound / approach normal speed
    double delta_area_m2 = 0.0;         // pi r* delta_max
    double area_increment_sum_m2 = 0.0; // sum over CVODE's steps of max(0, A_{k+1} - A_k)
    long solver_steps = 0;
    std::vector<std::string> solver_warnings;  // CVODE's warnings (none expected)
    std::vector<TrajectoryPoint> trajectory;  // every CVODE step, if asked for
};

NormalImpactResult cvode_normal_impact(const NormalImpactInput& in);

// Total normal force of the damped Hertz law at (delta, ddelta/dt) [N], Eqs. 2 and 7.
double normal_force(const contact::PairParameters& p, double overlap, double overlap_rate);

}  // namespace tribo::verify
