#pragma once
// Effective contact properties, paper Eqs. 3, 4, 8, 10. Pure functions, SI units.
// A wall is represented by passing no second body: r* = r_i and m* = m_i (Eqs. 3, 8).
#include "model/material.h"

#include <numbers>

namespace tribo::contact {

// Eq. 3, particle-particle: r* = r_i r_j / (r_i + r_j) [m].
inline double effective_radius(double r_i, double r_j) { return r_i * r_j / (r_i + r_j); }
// Eq. 3, particle-wall: r* = r_i.
inline double effective_radius_wall(double r_i) { return r_i; }
// Eq. 3 with the wall as a body of radius of curvature R (Hertz: 1/r* = 1/r_i + 1/R): R > 0 for a
// convex wall (the baffle's rounded edges, R = t/2), R < 0 for a concave one (inside the tube,
// R = -R_tube, so r* = r_i R_tube / (R_tube - r_i)). The wall-curvature option (contact.wall_curvature = "curved", a declared reading).
inline double effective_radius_curved_wall(double r_i, double R) { return r_i * R / (r_i + R); }

// Eq. 8, particle-particle: m* = m_i m_j / (m_i + m_j) [kg].
inline double effective_mass(double m_i, double m_j) { return m_i * m_j / (m_i + m_j); }
// Eq. 8, particle-wall: m* = m_i.
inline double effective_mass_wall(double m_i) { return m_i; }

// Compliance term of Eq. 4: (1 - nu)/(2 G) = (1 - nu^2)/Y (reading notes); zero for a rigid body.
inline double normal_compliance(const model::Material& m) {
    return m.rigid() ? 0.0 : (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus_Pa;
}
// Compliance term of Eq. 10: (2 - nu)/G; zero for a rigid body.
inline double shear_compliance(const model::Material& m) {
    return m.rigid() ? 0.0 : (2.0 - m.poisson_ratio) / m.shear_modulus_Pa();
}

// Eq. 4: Y* = ((1 - nu_i)/(2 G_i) + (1 - nu_j)/(2 G_j))^-1 [Pa].
inline double effective_youngs_modulus(const model::Material& i, const model::Material& j) {
    return 1.0 / (normal_compliance(i) + normal_compliance(j));
}
// Eq. 10: G* = ((2 - nu_i)/G_i + (2 - nu_j)/G_j)^-1 [Pa].
inline double effective_shear_modulus(const model::Material& i, const model::Material& j) {
    return 1.0 / (shear_compliance(i) + shear_compliance(j));
}

// Mass and moment of inertia of a solid sphere.
inline double sphere_mass(double radius_m, double density_kg_m3) {
    return density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m;
}
inline double sphere_inertia(double mass_kg, double radius_m) { return 0.4 * mass_kg * radius_m * radius_m; }

}  // namespace tribo::contact
