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
PairParameters particle_pair(const Material& mi, double ri, const Material& mj, double rj,
                             double friction, double restitution);
PairParameters particle_wall(const Material& mi, double ri, const Material& wall, double friction,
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

// Evaluates the law and updates the contact history in place.
ContactForces evaluate_contact(const PairParameters& p, const ContactKinematics& k, ContactHistory& h,
                               const ContactOptions& options);

}  // namespace tribo::contact
