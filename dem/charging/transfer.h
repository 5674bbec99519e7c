#pragma once
// Charge moved by one step of a growing contact (paper Eqs. 12-18, integrated exactly over the
// step's area increase dA as the reading notes derive). Pure functions, SI units.
//
// With surface densities sigma = q / S, S = 4 pi r^2, and n_ij the unit normal from i to its
// partner, Eq. 12 with Eqs. 20-21 reads
//   particle-wall:     dq_i/dA = kappa (sigma_sat - sigma_i - eps0 E_near . n_iw)        (Eqs. 13, 16)
//   particle-particle: dq_i/dA = -dq_j/dA = -kappa D,
//                      D = (sigma_i - sigma_j) - eps0 Gamma_ij + eps0 E_near . n_ij       (Eqs. 14, 17, 18)
// (the sigma_i and sigma_i - sigma_j terms are the self field E_ij of Eq. 21). Over an area
// increase dA with the near field held for the step:
//   wall: q_i relaxes towards q* = S_i (sigma_sat - eps0 E.n) by the factor exp(-kappa dA / S_i);
//   pair: D decays by exp(-kappa dA (1/S_i + 1/S_j)) and dq_i = -(D_before - D_after) / (1/S_i + 1/S_j).
// (The reading notes print the pair formula with the opposite sign; with their D, charge would
// flow from the less to the more charged particle. Eq. 17 itself gives the sign used here.)
#include <cmath>
#include <numbers>

namespace tribo::charging {

inline double sphere_surface(double radius_m) { return 4.0 * std::numbers::pi * radius_m * radius_m; }

// Charge gained by particle i [C] in contact with a grounded wall. sigma_sat = eps0 Gamma_PW
// (Eq. 13); eps0_field_n = eps0 E_near . n_iw [C/m^2] (0 without a near field).
inline double wall_transfer(double q, double surface, double sigma_sat, double eps0_field_n, double kappa, double dA) {
    const double target = surface * (sigma_sat - eps0_field_n);
    return (target - q) * -std::expm1(-kappa * dA / surface);  // (q* - q)(1 - e^(-kappa dA/S))
}

// Charge gained by particle i [C] (particle j gains the opposite). eps0_gamma = eps0 Gamma_ij
// [C/m^2] (0 for one species); eps0_field_n = eps0 E_near . n_ij at the contact point.
inline double pair_transfer(double q_i, double surface_i, double q_j, double surface_j, double eps0_gamma,
                            double eps0_field_n, double kappa, double dA) {
    const double inv = 1.0 / surface_i + 1.0 / surface_j;
    const double d_before = q_i / surface_i - q_j / surface_j - eps0_gamma + eps0_field_n;
    // D_before - D_after = D_before (1 - e^(-kappa dA inv))
    return -d_before * -std::expm1(-kappa * dA * inv) / inv;
}

}  // namespace tribo::charging
