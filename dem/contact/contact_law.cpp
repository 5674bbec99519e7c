#include "dem/contact/contact_law.h"

namespace tribo::contact {

PairParameters particle_pair(const Material& mi, double ri, const Material& mj, double rj,
                             double friction, double restitution) {
    PairParameters p;
    p.r_eff = effective_radius(ri, rj);                                                  // Eq. 3
    p.m_eff = effective_mass(sphere_mass(ri, mi.density_kg_m3), sphere_mass(rj, mj.density_kg_m3));  // Eq. 8
    p.Y_eff = effective_youngs_modulus(mi, mj);                                          // Eq. 4
    p.G_eff = effective_shear_modulus(mi, mj);                                           // Eq. 10
    p.friction = friction;
    p.beta = damping_ratio_from_restitution(restitution);
    return with_coefficients(p);
}

PairParameters particle_wall(const Material& mi, double ri, const Material& wall, double friction,
                             double restitution) {
    PairParameters p;
    p.r_eff = effective_radius_wall(ri);                              // Eq. 3
    p.m_eff = effective_mass_wall(sphere_mass(ri, mi.density_kg_m3));  // Eq. 8
    p.Y_eff = effective_youngs_modulus(mi, wall);                     // Eq. 4
    p.G_eff = effective_shear_modulus(mi, wall);                      // Eq. 10
    p.friction = friction;
    p.beta = damping_ratio_from_restitution(restitution);
    return with_coefficients(p);
}

PairParameters with_coefficients(PairParameters p) {
    const double sr = std::sqrt(p.r_eff);
    p.hertz_k = 4.0 / 3.0 * p.Y_eff * sr;                          // Eq. 2
    p.shear_k = 8.0 * p.G_eff * sr;                                // Eq. 6 (S_t = 8 G* sqrt(r* delta))
    p.normal_c = dashpot_coefficient(p.beta, p.m_eff, 2.0 * p.Y_eff * sr);  // Eq. 7 at delta = 1
    p.shear_c = dashpot_coefficient(p.beta, p.m_eff, p.shear_k);             // Eq. 9 at delta = 1
    return p;
}

ContactForces evaluate_contact(const PairParameters& p, const ContactKinematics& k, ContactHistory& h,
                               const ContactOptions& options) {
    const Vec3& n = k.normal;
    const double d = k.overlap;
    const double sqrt_d = std::sqrt(d), fourth_d = std::sqrt(sqrt_d);
    // 1. Hertz normal force, Eq. 2: (4/3) Y* sqrt(r*) delta^(3/2).
    const double f_hertz = p.hertz_k * d * sqrt_d;

    // 2. Shear spring, Eqs. 6 then 5. The stiffness is taken at the mid-step overlap, so the
    //    increment integrates S_t du over the step to second order.
    const Vec3 du_t = k.slip_displacement - k.slip_displacement.dot(n) * n;
    const double st_mid = p.shear_k * std::sqrt(0.5 * (d + k.overlap_before));
    const Vec3 rotated = rotate_into_plane(h.shear_spring, n);
    const ShearSpringUpdate spring = update_shear_spring(rotated, st_mid, du_t, p.friction, f_hertz);

    // 3. Normal dashpot, Eq. 7: F = -c_n v_n with c_n = 2 sqrt(5/6) beta sqrt(m* S_n).
    const double v_n = k.relative_velocity.dot(n);
    double f_damp_n = -p.normal_c * fourth_d * v_n;

    // 4. Shear dashpot, Eq. 9, active according to the chosen reading.
    const Vec3 v_t = k.relative_velocity - v_n * n;
    bool shear_dashpot_on = false;
    switch (options.shear_dashpot) {
        case ShearDashpot::while_sticking: shear_dashpot_on = !spring.sliding; break;
        case ShearDashpot::while_slipping: shear_dashpot_on = spring.sliding; break;
        case ShearDashpot::always: shear_dashpot_on = true; break;
        case ShearDashpot::never: shear_dashpot_on = false; break;
    }
    const double c_t = shear_dashpot_on ? p.shear_c * fourth_d : 0.0;
    Vec3 f_tangential = spring.force - c_t * v_t;

    double f_normal = f_hertz + f_damp_n;
    if (options.contact_end == ContactEnd::no_tension && f_normal < 0.0) {
        // No tension: a contact that would pull carries no force at all.
        f_normal = 0.0;
        f_damp_n = -f_hertz;
        f_tangential.setZero();
    }

    ContactForces out;
    out.on_i = f_normal * n + f_tangential;
    out.normal_hertz = f_hertz;
    out.normal_damping = f_damp_n;
    out.tangential = f_tangential;
    out.sliding = spring.sliding;
    out.damping_power = -(f_damp_n * v_n + (f_tangential - spring.force).dot(v_t));
    // Energy of the shear spring over the step, U = |F_s|^2 / (2 S). The bodies do the work
    // -(F_s,0 + F_s)/2 . du_t on it (the trapezoid that velocity Verlet applies); at S_mid it
    // stores (|F_s|^2 - |F_s,0|^2) / (2 S_mid) of that, and Coulomb slip dissipates the rest
    // (zero while sticking). Moving the stiffness from S(delta_before) to S_mid at the old force,
    // and from S_mid to S(delta) at the new one, changes U without any work: stiffness_work.
    const double st_now = p.shear_k * sqrt_d;
    const double inv_mid = st_mid > 0.0 ? 1.0 / st_mid : 0.0, inv_now = st_now > 0.0 ? 1.0 / st_now : 0.0;
    const double f_old_sq = rotated.squaredNorm(), f_new_sq = spring.force.squaredNorm();
    out.friction_work = spring.sliding ? -0.5 * (rotated + spring.force).dot(du_t) - 0.5 * (f_new_sq - f_old_sq) * inv_mid
                                       : 0.0;
    out.stiffness_work = 0.5 * f_old_sq * (inv_mid - h.shear_compliance) + 0.5 * f_new_sq * (inv_now - inv_mid);

    h.shear_spring = spring.force;
    h.overlap = d;
    h.shear_compliance = inv_now;
    return out;
}

}  // namespace tribo::contact
