#pragma once
// Oblique impact of a sphere on a wall, or of two spheres, integrated by CVODE: normal,
// tangential and rotational motion in the plane of incidence, with the Mindlin shear spring and
// its Coulomb stick/slip transitions located as events.
//
// Mathematics (plane x-z, spins about y; n the unit normal from j to i, t = y x n):
//     m* dV/dt = (F_n^h + F_n^d) n + F_t t                    relative centre velocity V (Eqs. 1, 2, 7)
//     I_i dw_i/dt = -l_i F_t,   I_j dw_j/dt = -l_j F_t        lever arms l = r - delta/2
//     slip velocity  v_s = V.t - (w_i l_i + w_j l_j)
//     stick:  dF_s/dt = -S_t(delta) v_s,  S_t = 8 G* sqrt(r* delta)   (Eq. 6 in the limit dt -> 0)
//     slip:   F_s = s mu F_n^h, s = +-1                                (Eq. 5)
//     F_t = F_s + shear dashpot (Eq. 9) according to the chosen reading.
// Events: stick -> slip whenever |F_s| reaches mu F_n^h (to within a margin of 100 rtol of the
// largest limit) and a sticking spring would outgrow it; slip -> stick when the spring's rate
// -s S_t v_s falls below the limit's rate mu dF_n^h/dt; separation when delta returns to zero (or
// the normal force to zero under "no tension"). At first touch, where both forces vanish, the
// mode follows from the limit of their ratio (oblique_impact.cpp). The new mode is chosen from
// the state by the rate condition, not from which root fired (a root reached only to round-off
// must not flip it). With mu = 0 the contact slides throughout with F_s = 0 and has no such
// events. The spring rotates with the contact plane, as the DEM's incremental update does (its
// component along t is kept).
// Reference: in gross sliding, e_t = 1 - mu (1 + e)/tan(theta) and w' = (5/2) mu (1 + e) v_n / R
// for a sphere on a wall.
#include "dem/contact/options.h"
#include "dem/contact/pair_parameters.h"

#include <string>
#include <vector>

namespace tribo::verify {

struct ObliqueImpactInput {
    contact::PairParameters pair;
    double radius_i = 0.0, mass_i = 0.0;  // [m], [kg]
    bool wall = true;                      // j is a static wall
    double radius_j = 0.0, mass_j = 0.0;   // for a sphere j
    double normal_speed = 1.0;             // approach speed along the normal [m/s]
    double tangential_speed = 0.0;         // tangential speed of i's centre relative to j's [m/s]
    double spin_i = 0.0, spin_j = 0.0;     // initial spins about y [rad/s]
    contact::ContactOptions options;
    double rtol = 1e-11;
};

struct ObliqueImpactResult {
    double max_overlap_m = 0.0;
    double contact_time_s = 0.0;
    double normal_restitution = 0.0;      // -V'.n / V0.n
    double tangential_restitution = 0.0;  // V'.t / V0.t (centre velocity); 0 if V0.t = 0
    double rebound_normal_velocity_m_s = 0.0;      // V'.n, relative centre velocity after the contact
    double rebound_tangential_velocity_m_s = 0.0;  // V'.t
    double rebound_spin_i = 0.0;          // [rad/s]
    double rebound_spin_j = 0.0;
    double incidence_angle_deg = 0.0;     // of the centre velocity, from the normal
    double rebound_angle_contact_deg = 0.0;  // atan(v_s' / v_n') of the contact point after rebound
    double delta_area_m2 = 0.0;           // pi r* delta_max
    int stick_slip_transitions = 0;       // mode changes (Coulomb rules in oblique_model.h; a chatter along the limit counts each cycle)
    bool starts_sliding = false;          // slides from first touch (always without friction, if v_s != 0)
    std::vector<std::string> solver_warnings;  // CVODE's warnings (none expected)
};

ObliqueImpactResult cvode_oblique_impact(const ObliqueImpactInput& in);

}  // namespace tribo::verify
