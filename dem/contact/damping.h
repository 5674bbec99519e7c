#pragma once
// Viscous dashpots of the Hertz-Mindlin model, paper Eqs. 7 and 9, and the damping ratio beta.
// The coefficient c = 2 sqrt(5/6) beta sqrt(m* S) scales as delta^(1/4) (S ~ sqrt(delta)): the
// DEM derives it once per pair at delta = 1 (pair_parameters.cpp) and the law (law.h) scales it
// by delta^(1/4) over T; verify/'s CVODE right-hand sides take it at the current stiffness.
#include "dem/contact/lane_math.h"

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

// Eq. 7, normal dashpot: F = -c_n v_n with c_n = c_n(1) delta^(1/4), where c_n(1) is the
// coefficient at delta = 1 [kg/s] and v_n the normal relative velocity [m/s] (> 0: separating).
template <class T> inline T normal_dashpot_force(const T& c_at_unit_overlap, const T& fourth_root_overlap, const T& v_n) {
    return -c_at_unit_overlap * fourth_root_overlap * v_n;
}

// Eq. 9, shear dashpot coefficient c_t = c_t(1) delta^(1/4) where it acts, else zero [kg/s].
template <class T>
inline T shear_dashpot_coefficient(const T& c_at_unit_overlap, const T& fourth_root_overlap, const MaskOf<T>& acts) {
    return where(acts, c_at_unit_overlap * fourth_root_overlap, T{});
}

}  // namespace tribo::contact
