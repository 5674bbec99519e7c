#pragma once
// Everything the contact law (law.h) needs about a pair of bodies, computed once per pair of
// species: the effective properties (Eqs. 3, 4, 8, 10), friction and damping, and the law's
// coefficients derived from them. The same for particle-particle and particle-wall contacts.
#include "dem/contact/effective.h"

namespace tribo::contact {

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
// The same on a curved wall of radius of curvature R (effective.h: R > 0 convex, R < 0 concave).
PairParameters particle_curved_wall(const model::Material& mi, double ri, const model::Material& wall, double friction,
                                    double restitution, double R);

}  // namespace tribo::contact
