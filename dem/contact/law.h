#pragma once
// The Hertz-Mindlin contact law of Section 2.1, one fixed pipeline over T (numerics/simd_lanes.h:
// T = double is one contact, Lanes2/4/8 are two, four or eight side by side), in the order of
// a granular model's force calculation (as in LAMMPS GRANULAR): the geometry once
// (kinematics.h), then
//   1. contact area and its increase, Eq. 11        4. Coulomb limit, Eq. 5
//   2. Hertz normal force, Eq. 2                    5. Mindlin tangential spring, Eq. 6, with
//   3. normal dashpot, Eq. 7                           its shear dashpot, Eq. 9
// and the torques of the tangential force. The same law serves particle-particle and
// particle-wall contacts; only the pair parameters (pair_parameters.h) differ. The engine's
// SIMD blocks and the one-contact path (verify's stepper, the tests) run this same code.
#include "dem/contact/contact_area.h"
#include "dem/contact/damping.h"
#include "dem/contact/hertz_normal.h"
#include "dem/contact/kinematics.h"
#include "dem/contact/options.h"
#include "dem/contact/pair_parameters.h"
#include "dem/contact/tangential.h"

namespace tribo::contact {

// The law's coefficients of each contact's pair, as in PairParameters.
template <class T> struct Coefficients {
    T r_eff, hertz_k, shear_k, normal_c, shear_c, friction;
};
inline Coefficients<double> coefficients(const PairParameters& p) {
    return {p.r_eff, p.hertz_k, p.shear_k, p.normal_c, p.shear_c, p.friction};
}

// Per-contact history (lives with the interaction, not the species): stored as ContactHistory,
// read into History<T> for the law and written back.
struct ContactHistory {
    Vec3 shear_spring = Vec3::Zero();  // F_s^h of Eq. 5 [N], on body i
    double overlap = 0.0;              // overlap at the last evaluation [m]
    double shear_compliance = 0.0;     // 1 / S_t at the last evaluation (0 before the first) [m/N]
};
template <class T> struct History {
    V3<T> shear_spring;
    T overlap, shear_compliance;
};

// What the law gives of one contact.
template <class T> struct ContactForces {
    V3<T> on_i;              // total contact force on i (j receives -on_i) [N]
    T normal_hertz;          // F_n^h [N]
    T normal_damping;        // normal dashpot force along the normal [N]
    V3<T> tangential;        // shear spring + shear dashpot [N]
    MaskOf<T> sliding;
    T damping_power;         // power taken out by the two dashpots at this instant [W]
    T friction_work;         // energy dissipated by Coulomb slip during this step [J]
    // Energy the spring's stored energy |F_s|^2 / (2 S_t) gains when S_t changes with the
    // overlap at a fixed force: the incremental Mindlin spring of Eq. 6 is not conservative,
    // and energy balances must count this term [J] (either sign).
    T stiffness_work;
};
template <class T> struct ContactResult {
    T area, area_increase;   // A(t + dt) and dA of this step (Eq. 11) [m^2]
    ContactForces<T> forces;
    V3<T> torque_i, torque_j;  // [N m]
    // The geometry's values the engine books:
    T overlap;                 // [m]
    V3<T> normal;              // from j (or the wall) towards i
    T approach_speed;          // -v_rel . n, > 0 while approaching [m/s]
    V3<T> relative_velocity;   // of i's contact point relative to j's [m/s]
};

// The law: one contact per lane, its history h updated in place.
template <class T>
inline ContactResult<T> contact_law(const Coefficients<T>& p, const ContactGeometry<T>& g, History<T>& h,
                                    const ContactOptions& options) {
    const V3<T>& n = g.normal;
    const T d = g.overlap, d_before = h.overlap;
    const T sqrt_d = sqrt(d), fourth_d = sqrt(sqrt_d);
    ContactResult<T> out;

    // 1. Contact area and its increase over the step, Eq. 11.
    const T area_before = contact_area(p.r_eff, d_before);

    // 2. Hertz normal force, Eq. 2: F_n^h = (4/3) Y* sqrt(r*) delta^(3/2).
    const T f_hertz = hertz_force(p.hertz_k, d, sqrt_d);

    // 3. Normal dashpot, Eq. 7: F = -c_n v_n with c_n = 2 sqrt(5/6) beta sqrt(m* S_n).
    const T v_n = dot(g.relative_velocity, n);
    T f_damp_n = normal_dashpot_force(p.normal_c, fourth_d, v_n);

    // 4. Coulomb limit, Eq. 5: |F_s| <= mu F_n^h.
    const T limit = coulomb_limit(p.friction, f_hertz);

    // 5. Mindlin shear spring, Eq. 6 then 5. The stiffness is taken at the mid-step overlap, so
    //    the increment integrates S_t du over the step to second order.
    const V3<T> du_t = tangential_part(g.slip_displacement, n);
    const T st_mid = p.shear_k * sqrt(0.5 * (d + d_before));
    const V3<T> rotated = rotate_into_plane(h.shear_spring, n);
    const ShearSpring<T> spring = mindlin_spring(rotated, st_mid, du_t, limit);
    //    Its shear dashpot, Eq. 9, active according to the chosen reading.
    const V3<T> v_t = g.relative_velocity - v_n * n;
    MaskOf<T> shear_dashpot_on = all_true<T>();
    switch (options.shear_dashpot) {
        case ShearDashpot::while_sticking: shear_dashpot_on = !spring.sliding; break;
        case ShearDashpot::while_slipping: shear_dashpot_on = spring.sliding; break;
        case ShearDashpot::always: break;
        case ShearDashpot::never: shear_dashpot_on = !shear_dashpot_on; break;
    }
    V3<T> f_tangential = spring.force - shear_dashpot_coefficient(p.shear_c, fourth_d, shear_dashpot_on) * v_t;

    T f_normal = f_hertz + f_damp_n;
    if (options.contact_end == ContactEnd::no_tension) {
        // No tension: a contact that would pull carries no force at all.
        const MaskOf<T> pulls = f_normal < 0.0;
        f_normal = where(pulls, T{}, f_normal);
        f_damp_n = where(pulls, -f_hertz, f_damp_n);
        f_tangential = where(pulls, zero_vector<T>(), f_tangential);
    }

    ContactForces<T>& f = out.forces;
    f.on_i = f_normal * n + f_tangential;
    f.normal_hertz = f_hertz;
    f.normal_damping = f_damp_n;
    f.tangential = f_tangential;
    f.sliding = spring.sliding;
    f.damping_power = -(f_damp_n * v_n + dot(f_tangential - spring.force, v_t));
    // Energy of the shear spring over the step, U = |F_s|^2 / (2 S). The bodies do the work
    // -(F_s,0 + F_s)/2 . du_t on it (the trapezoid that velocity Verlet applies); at S_mid it
    // stores (|F_s|^2 - |F_s,0|^2) / (2 S_mid) of that, and Coulomb slip dissipates the rest
    // (zero while sticking). Moving the stiffness from S(delta_before) to S_mid at the old force,
    // and from S_mid to S(delta) at the new one, changes U without any work: stiffness_work.
    const T st_now = p.shear_k * sqrt_d;
    const T inv_mid = where(0.0 < st_mid, 1.0 / st_mid, T{});
    const T inv_now = where(0.0 < st_now, 1.0 / st_now, T{});
    const T f_old_sq = squared_norm(rotated), f_new_sq = squared_norm(spring.force);
    f.friction_work = where(spring.sliding, -0.5 * dot(rotated + spring.force, du_t) - 0.5 * (f_new_sq - f_old_sq) * inv_mid,
                            T{});
    f.stiffness_work = 0.5 * f_old_sq * (inv_mid - h.shear_compliance) + 0.5 * f_new_sq * (inv_now - inv_mid);

    // Torques of the tangential force, levers along n: l_i n x F_t on i and l_j n x (-F_t) on j.
    const V3<T> n_cross_f = cross(n, f_tangential);
    out.torque_i = dot(g.lever_i, n) * n_cross_f;
    out.torque_j = -dot(g.lever_j, n) * n_cross_f;
    out.area = contact_area(p.r_eff, d);
    out.area_increase = contact_area_increase(area_before, out.area);
    out.overlap = d;
    out.normal = n;
    out.approach_speed = -v_n;
    out.relative_velocity = g.relative_velocity;

    h.shear_spring = spring.force;
    h.overlap = d;
    h.shear_compliance = inv_now;
    return out;
}

// The law for one contact on its stored history (updated in place).
inline ContactResult<double> contact_law(const PairParameters& p, const ContactGeometry<double>& g, ContactHistory& h,
                                         const ContactOptions& options) {
    History<double> lane{to_v3(h.shear_spring), h.overlap, h.shear_compliance};
    const ContactResult<double> r = contact_law(coefficients(p), g, lane, options);
    h = {lane.shear_spring, lane.overlap, lane.shear_compliance};
    return r;
}

}  // namespace tribo::contact
