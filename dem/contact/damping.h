#pragma once
// Viscous dashpots of the Hertz-Mindlin model, paper Eqs. 7 and 9, and the damping ratio beta.
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tribo::contact {

// Damping ratio from the coefficient of restitution: beta = -ln e / sqrt(ln^2 e + pi^2) >= 0
// (reading notes; Eqs. 7, 9). e = 1 gives beta = 0; e -> 0 gives beta -> 1.
inline double damping_ratio_from_restitution(double e) {
    if (!(e > 0.0 && e <= 1.0)) throw std::domain_error("restitution must lie in (0, 1]");
    const double l = std::log(e);
    return -l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

// Inverse: e = exp(-pi beta / sqrt(1 - beta^2)), for 0 <= beta < 1.
inline double restitution_from_damping_ratio(double beta) {
    if (!(beta >= 0.0 && beta < 1.0)) throw std::domain_error("damping ratio must lie in [0, 1)");
    return std::exp(-std::numbers::pi * beta / std::sqrt(1.0 - beta * beta));
}

// Dashpot coefficient of Eqs. 7 and 9: c = 2 sqrt(5/6) beta sqrt(m* S) [kg/s], where S is the
// tangent stiffness of the spring it accompanies (S_n = 2 Y* sqrt(r* delta) for Eq. 7,
// S_t = 8 G* sqrt(r* delta) for Eq. 9). The force opposes the relative velocity: F_d = -c v.
inline double dashpot_coefficient(double beta, double m_eff, double stiffness) {
    return 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(m_eff * stiffness);
}

}  // namespace tribo::contact
