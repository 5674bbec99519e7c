#include "dem/contact/pair_parameters.h"

#include "dem/contact/damping.h"
#include "dem/contact/hertz_normal.h"

#include <cmath>

namespace tribo::contact {

PairParameters particle_pair(const model::Material& mi, double ri, const model::Material& mj, double rj,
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

PairParameters particle_wall(const model::Material& mi, double ri, const model::Material& wall, double friction,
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

PairParameters particle_curved_wall(const model::Material& mi, double ri, const model::Material& wall, double friction,
                                    double restitution, double R) {
    PairParameters p = particle_wall(mi, ri, wall, friction, restitution);
    p.r_eff = effective_radius_curved_wall(ri, R);  // Eq. 3 with the wall's curvature
    return with_coefficients(p);
}

PairParameters with_coefficients(PairParameters p) {
    const double sr = std::sqrt(p.r_eff);
    p.hertz_k = hertz_coefficient(p.Y_eff, sr);                    // Eq. 2
    p.shear_k = 8.0 * p.G_eff * sr;                                // Eq. 6 (S_t = 8 G* sqrt(r* delta))
    p.normal_c = dashpot_coefficient(p.beta, p.m_eff, 2.0 * p.Y_eff * sr);  // Eq. 7 at delta = 1
    p.shear_c = dashpot_coefficient(p.beta, p.m_eff, p.shear_k);             // Eq. 9 at delta = 1
    return p;
}

}  // namespace tribo::contact
