#pragma once
// Charging parameters from saturation measurements (paper Section 2.2, 4.1.1):
//   surface charge density   sigma = q / (4 pi r^2)
//   Eq. 15 (Cruise et al.)   sigma_sat(r) = a + b / r, a fit through two measured sizes
//   Eq. 13 (particle-wall)   Gamma_PW = sigma_sat,i / eps0
//   Eq. 14 (particle-pair)   Gamma_ij = (sigma_sat,i - sigma_sat,j) / eps0
// Pure functions, SI units.
#include "input/csv_table.h"

#include <numbers>

#include <string>
#include <vector>

namespace tribo::charging {

inline constexpr double epsilon0 = 8.8541878128e-12;  // vacuum permittivity [F/m] (CODATA 2018)

// Eq. 15 for one particle material charged against one cup (or wall) material.
struct SaturationFit {
    std::string cup, particle;
    double a_C_m2 = 0.0;  // sigma of an infinite plane [C/m^2]
    double b_C_m = 0.0;   // size term [C/m]
    double sigma_at(double radius_m) const { return a_C_m2 + b_C_m / radius_m; }
};

inline double surface_density(double charge_C, double radius_m) { return charge_C / (4.0 * std::numbers::pi * radius_m * radius_m); }

// The line sigma = a + b/r through (r1, q1/(4 pi r1^2)) and (r2, q2/(4 pi r2^2)).
SaturationFit fit_saturation(std::string cup, std::string particle, double r1, double q1, double r2, double q2);

// One fit per cup/particle pair of a Table 1-style CSV (columns cup, particle, radius_mm,
// qsat_avg_C); each pair needs exactly two radii. Errors name the file and the pair.
std::vector<SaturationFit> fit_saturation_table(const input::CsvTable& t);
const SaturationFit& find_fit(const std::vector<SaturationFit>& fits, const std::string& cup, const std::string& particle);

inline double gamma_wall(const SaturationFit& wall_fit, double radius_m) { return wall_fit.sigma_at(radius_m) / epsilon0; }  // Eq. 13
inline double gamma_pair(double sigma_i, double sigma_j) { return (sigma_i - sigma_j) / epsilon0; }                         // Eq. 14

}  // namespace tribo::charging
