#pragma once
// The Hertz-Mindlin contact law of Section 2.1 composed from its parts, in the fixed order of the
// paper's algorithm: Hertz normal force (Eq. 2), shear spring with Coulomb limit (Eqs. 5-6),
// normal dashpot (Eq. 7), shear dashpot (Eq. 9). The same function serves particle-particle and
// particle-wall contacts; only the pair parameters differ (Eqs. 3, 4, 8, 10).
#include "dem/contact/damping.h"
#include "dem/contact/effective.h"
#include "dem/contact/hertz_normal.h"
#include "dem/contact/options.h"
#include "dem/contact/tangential.h"

namespace tribo::contact {

// Everything the law needs about a pair of bodies; computed once per pair of species.
struct PairParameters {
    double r_eff = 0.0;     // r*, Eq. 3 [m]
    double m_eff = 0.0;     // m*, Eq. 8 [kg]
    double Y_eff = 0.0;     // Y*, Eq. 4 [Pa]
    double G_eff = 0.0;     // G*, Eq. 10 [Pa]
    double friction = 0.0;  // mu of Eq. 5 [-]
    double beta = 0.0;      // damping ratio of Eqs. 7, 9 [-]
    // Derived once by with_coefficients(), so that a contact costs two square roots:
    double hertz_k = 0.0;   // (4/3) Y* sqrt(r*):        F_n^h = hertz_k delta^(3/2)      (Eq. 2)
    double shear_k = 0.0;   // 8 G* sqrt(r*):            S_t = shear_k delta^(1/2)        (Eq. 6)
    double normal_c = 0.0;  // 2 sqrt(5/6) beta sqrt(2 m* Y* sqrt(r*)): c_n = normal_c delta^(1/4) (Eq. 7)
    double shear_c = 0.0;   // 2 sqrt(5/6) beta sqrt(8 m* G* sqrt(r*)): c_t = shear_c delta^(1/4)  (Eq. 9)
};

// Fills the derived coefficients from the physical ones (call after changing any of them).
PairParameters with_coefficients(PairParameters p);

// Pair parameters of two spheres (i, j) or of sphere i on a wall of material `wall`.
PairParameters particle_pair(const model::Material& mi, double ri, const model::Material& mj, double rj,
                             double friction, double restitution);
PairParameters particle_wall(const model::Material& mi, double ri, const model::Material& wall, double friction,
                             double restitution);

// Geometry and kinematics of one contact at the end of a step.
struct ContactKinematics {
    Vec3 normal;              // unit normal pointing from body j (or the wall) towards body i
    double overlap = 0.0;     // delta > 0 [m]
    double overlap_before = 0.0;  // delta at the start of the step (0 for a new contact) [m]
    Vec3 slip_displacement;   // displacement of i's contact point relative to j's over the step [m]
    Vec3 relative_velocity;   // velocity of i's contact point relative to j's, for the dashpots [m/s]
};

// Per-contact history (lives with the interaction, not the species).
struct ContactHistory {
    Vec3 shear_spring = Vec3::Zero();  // F_s^h of Eq. 5 [N], on body i
    double overlap = 0.0;              // overlap at the last evaluation [m]
    double shear_compliance = 0.0;     // 1 / S_t at the last evaluation (0 before the first) [m/N]
};

struct ContactForces {
    Vec3 on_i;               // total contact force on i (j receives -on_i) [N]
    double normal_hertz;     // F_n^h [N]
    double normal_damping;   // normal dashpot force along the normal [N]
    Vec3 tangential;         // shear spring + shear dashpot [N]
    bool sliding;
    double damping_power;    // power taken out by the two dashpots at this instant [W]
    double friction_work;    // energy dissipated by Coulomb slip during this step [J]
    // Energy the spring's stored energy |F_s|^2 / (2 S_t) gains when S_t changes with the
    // overlap at a fixed force: the incremental Mindlin spring of Eq. 6 is not conservative,
    // and energy balances must count this term [J] (either sign).
    double stiffness_work;
};

// The law over lanes (lanes.h: one contact per lane; T = double is one contact). The coefficients
// of each lane's pair, its kinematics and its history, as ContactKinematics etc. above.
template <class T> struct LaneCoefficients {
    T r_eff, hertz_k, shear_k, normal_c, shear_c, friction;  // as in PairParameters
};
inline LaneCoefficients<double> lane_coefficients(const PairParameters& p) {
    return {p.r_eff, p.hertz_k, p.shear_k, p.normal_c, p.shear_c, p.friction};
}
inline LaneCoefficients<Lanes2> lane_coefficients(const PairParameters& a, const PairParameters& b) {
    return {Lanes2{a.r_eff, b.r_eff},       Lanes2{a.hertz_k, b.hertz_k}, Lanes2{a.shear_k, b.shear_k},
            Lanes2{a.normal_c, b.normal_c}, Lanes2{a.shear_c, b.shear_c}, Lanes2{a.friction, b.friction}};
}
template <class T> struct LaneKinematics {
    V3<T> normal;
    T overlap, overlap_before;
    V3<T> slip_displacement, relative_velocity;
};
template <class T> struct LaneHistory {
    V3<T> shear_spring;
    T overlap, shear_compliance;
};
template <class T> struct LaneForces {
    V3<T> on_i;
    T normal_hertz, normal_damping;
    V3<T> tangential;
    MaskOf<T> sliding;
    T damping_power, friction_work, stiffness_work;
};

template <class T>
inline LaneForces<T> evaluate_contact_lanes(const LaneCoefficients<T>& p, const LaneKinematics<T>& k, LaneHistory<T>& h,
                                            const ContactOptions& options) {
    const T zero = broadcast<T>(0.0), half = broadcast<T>(0.5);
    const V3<T>& n = k.normal;
    const T d = k.overlap;
    const T sqrt_d = lane_sqrt(d), fourth_d = lane_sqrt(sqrt_d);
    // 1. Hertz normal force, Eq. 2: (4/3) Y* sqrt(r*) delta^(3/2).
    const T f_hertz = p.hertz_k * d * sqrt_d;

    // 2. Shear spring, Eqs. 6 then 5. The stiffness is taken at the mid-step overlap, so the
    //    increment integrates S_t du over the step to second order.
    const V3<T> du_t = k.slip_displacement - dot(k.slip_displacement, n) * n;
    const T st_mid = p.shear_k * lane_sqrt(half * (d + k.overlap_before));
    const V3<T> rotated = rotate_into_plane_lanes(h.shear_spring, n);
    const ShearSpringLanes<T> spring = update_shear_spring_lanes(rotated, st_mid, du_t, p.friction, f_hertz);

    // 3. Normal dashpot, Eq. 7: F = -c_n v_n with c_n = 2 sqrt(5/6) beta sqrt(m* S_n).
    const T v_n = dot(k.relative_velocity, n);
    T f_damp_n = -p.normal_c * fourth_d * v_n;

    // 4. Shear dashpot, Eq. 9, active according to the chosen reading.
    const V3<T> v_t = k.relative_velocity - v_n * n;
    MaskOf<T> shear_dashpot_on = equal(zero, zero);
    switch (options.shear_dashpot) {
        case ShearDashpot::while_sticking: shear_dashpot_on = mask_not(spring.sliding); break;
        case ShearDashpot::while_slipping: shear_dashpot_on = spring.sliding; break;
        case ShearDashpot::always: break;
        case ShearDashpot::never: shear_dashpot_on = mask_not(shear_dashpot_on); break;
    }
    const T c_t = select(shear_dashpot_on, p.shear_c * fourth_d, zero);
    V3<T> f_tangential = spring.force - c_t * v_t;

    T f_normal = f_hertz + f_damp_n;
    if (options.contact_end == ContactEnd::no_tension) {
        // No tension: a contact that would pull carries no force at all.
        const MaskOf<T> pulls = less(f_normal, zero);
        f_normal = select(pulls, zero, f_normal);
        f_damp_n = select(pulls, -f_hertz, f_damp_n);
        f_tangential = select(pulls, V3<T>{zero, zero, zero}, f_tangential);
    }

    LaneForces<T> out;
    out.on_i = f_normal * n + f_tangential;
    out.normal_hertz = f_hertz;
    out.normal_damping = f_damp_n;
    out.tangential = f_tangential;
    out.sliding = spring.sliding;
    out.damping_power = -(f_damp_n * v_n + dot(f_tangential - spring.force, v_t));
    // Energy of the shear spring over the step, U = |F_s|^2 / (2 S). The bodies do the work
    // -(F_s,0 + F_s)/2 . du_t on it (the trapezoid that velocity Verlet applies); at S_mid it
    // stores (|F_s|^2 - |F_s,0|^2) / (2 S_mid) of that, and Coulomb slip dissipates the rest
    // (zero while sticking). Moving the stiffness from S(delta_before) to S_mid at the old force,
    // and from S_mid to S(delta) at the new one, changes U without any work: stiffness_work.
    const T one = broadcast<T>(1.0), minus_half = broadcast<T>(-0.5);
    const T st_now = p.shear_k * sqrt_d;
    const T inv_mid = select(less(zero, st_mid), one / st_mid, zero);
    const T inv_now = select(less(zero, st_now), one / st_now, zero);
    const T f_old_sq = squared_norm(rotated), f_new_sq = squared_norm(spring.force);
    out.friction_work = select(spring.sliding,
                               minus_half * dot(rotated + spring.force, du_t) - half * (f_new_sq - f_old_sq) * inv_mid,
                               zero);
    out.stiffness_work = half * f_old_sq * (inv_mid - h.shear_compliance) + half * f_new_sq * (inv_now - inv_mid);

    h.shear_spring = spring.force;
    h.overlap = d;
    h.shear_compliance = inv_now;
    return out;
}

// Evaluates the law and updates the contact history in place.
inline ContactForces evaluate_contact(const PairParameters& p, const ContactKinematics& k, ContactHistory& h,
                                      const ContactOptions& options) {
    const LaneKinematics<double> kl{to_lanes(k.normal), k.overlap, k.overlap_before, to_lanes(k.slip_displacement),
                                    to_lanes(k.relative_velocity)};
    LaneHistory<double> hl{to_lanes(h.shear_spring), h.overlap, h.shear_compliance};
    const LaneForces<double> f = evaluate_contact_lanes(lane_coefficients(p), kl, hl, options);
    h.shear_spring = to_eigen(hl.shear_spring);
    h.overlap = hl.overlap;
    h.shear_compliance = hl.shear_compliance;
    return {to_eigen(f.on_i), f.normal_hertz, f.normal_damping, to_eigen(f.tangential), f.sliding, f.damping_power,
            f.friction_work, f.stiffness_work};
}

}  // namespace tribo::contact
