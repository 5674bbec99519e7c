#pragma once
// kappa_c from one measured single-contact charge transfer (paper Section 2.2), and the forward
// forms that give the transfer from kappa_c (for synthetic data and tests). Pure, SI units:
// charges [C], radii [m], contact area dA [m^2] (the area swept by the contact, pi r* delta_max).
//
//   Eq. 16 (particle-wall)        kappa = 4 pi r^2 dq / (dA (q_sat - q))
//   Eq. 17 (dissimilar particles) kappa = 4 pi r_i^2 r_j^2 dq_i / (dA [r_j^2 (q_i,sat - q_i) - r_i^2 (q_j,sat - q_j)])
//   Eq. 18 (similar particles)    kappa = 4 pi r^2 dq_i / (dA (q_j - q_i))
//   Eq. 19 (similar, neutral)     kappa = 4 pi r^2 / dA
// dq is the change of the measured particle's charge (PW: the dropped one; PP: particle i). These
// are the paper's linear forms (one contact, kappa dA / (4 pi r^2) taken as small); the DEM
// integrates the same law exactly over the contact (dem/charging), which differs where that is not small.
#include <numbers>

namespace tribo::verify {

inline double sphere_surface(double r) { return 4.0 * std::numbers::pi * r * r; }

// Eq. 16
inline double kappa_wall(double r, double dq, double dA, double q_sat, double q) { return sphere_surface(r) * dq / (dA * (q_sat - q)); }
// Eq. 16 solved for dq
inline double transfer_wall(double r, double kappa, double dA, double q_sat, double q) {
    return kappa * dA * (q_sat - q) / sphere_surface(r);
}

// The bracket of Eq. 17 over 4 pi r_i^2 r_j^2: (q_i,sat - q_i)/(4 pi r_i^2) - (q_j,sat - q_j)/(4 pi r_j^2),
// the drive in surface densities.
inline double pair_drive(double r_i, double q_i_sat, double q_i, double r_j, double q_j_sat, double q_j) {
    return (q_i_sat - q_i) / sphere_surface(r_i) - (q_j_sat - q_j) / sphere_surface(r_j);
}
// Eq. 17 (dividing numerator and denominator by r_i^2 r_j^2)
inline double kappa_pair(double r_i, double q_i_sat, double q_i, double r_j, double q_j_sat, double q_j, double dq_i,
                         double dA) {
    return dq_i / (dA * pair_drive(r_i, q_i_sat, q_i, r_j, q_j_sat, q_j));
}
// Eq. 17 solved for dq_i
inline double transfer_pair(double r_i, double q_i_sat, double q_i, double r_j, double q_j_sat, double q_j, double kappa,
                            double dA) {
    return kappa * dA * pair_drive(r_i, q_i_sat, q_i, r_j, q_j_sat, q_j);
}

// Eq. 18
inline double kappa_similar(double r, double q_i, double q_j, double dq_i, double dA) {
    return sphere_surface(r) * dq_i / (dA * (q_j - q_i));
}
// Eq. 18 solved for dq_i
inline double transfer_similar(double r, double q_i, double q_j, double kappa, double dA) {
    return kappa * dA * (q_j - q_i) / sphere_surface(r);
}

// Eq. 19
inline double kappa_similar_neutral(double r, double dA) { return sphere_surface(r) / dA; }

}  // namespace tribo::verify
