#pragma once
// Hertz normal contact, paper Eq. 2, with the overlap delta > 0 while in contact
// (the paper's contact gap delta_c is -delta), and its elastic energy. Pure functions, SI units.
//
// Two forms, on purpose:
// - the DEM's (the contact law, law.h, and nothing else): the coefficient k_n = (4/3) Y* sqrt(r*)
//   derived once per pair of species, and the force k_n delta^(3/2) over T (numerics/simd_lanes.h);
// - the closed forms in Y*, r* and delta below them, which verify/'s CVODE right-hand sides
//   (an independent oracle for the DEM's law), the energy diagnostics and the tests use.
#include "dem/contact/lane_math.h"

#include <cmath>

namespace tribo::contact {

// Eq. 2, the coefficient of the DEM's form: k_n = (4/3) Y* sqrt(r*) [N/m^(3/2)].
inline double hertz_coefficient(double Y_eff, double sqrt_r_eff) { return 4.0 / 3.0 * Y_eff * sqrt_r_eff; }
// Eq. 2: F_n^h = k_n delta^(3/2) [N], given delta > 0 and its square root.
template <class T> inline T hertz_force(const T& k_n, const T& overlap, const T& sqrt_overlap) {
    return k_n * overlap * sqrt_overlap;
}

// Eq. 2: F_n^h = (4/3) Y* sqrt(r*) delta^(3/2) [N]; zero without overlap.
inline double hertz_normal_force(double Y_eff, double r_eff, double overlap) {
    return overlap > 0.0 ? 4.0 / 3.0 * Y_eff * std::sqrt(r_eff) * overlap * std::sqrt(overlap) : 0.0;
}

// Tangent normal stiffness dF/d delta = S_n = 2 Y* sqrt(r* delta) [N/m] (reading notes, Eq. 7).
inline double hertz_normal_stiffness(double Y_eff, double r_eff, double overlap) {
    return overlap > 0.0 ? 2.0 * Y_eff * std::sqrt(r_eff * overlap) : 0.0;
}

// Elastic energy stored by Eq. 2: U = (8/15) Y* sqrt(r*) delta^(5/2) [J].
inline double hertz_elastic_energy(double Y_eff, double r_eff, double overlap) {
    return overlap > 0.0 ? 8.0 / 15.0 * Y_eff * std::sqrt(r_eff) * overlap * overlap * std::sqrt(overlap) : 0.0;
}

// Mindlin tangent shear stiffness S_t = 8 G* sqrt(r* delta) [N/m] (reading notes, Eqs. 6, 9).
inline double mindlin_shear_stiffness(double G_eff, double r_eff, double overlap) {
    return overlap > 0.0 ? 8.0 * G_eff * std::sqrt(r_eff * overlap) : 0.0;
}

// Closed forms of the undamped Hertz impact at approach speed v (used by tests and as scales):
// delta_max = (15 m* v^2 / (16 Y* sqrt(r*)))^(2/5).
inline double hertz_max_overlap(double m_eff, double Y_eff, double r_eff, double speed) {
    return std::pow(15.0 * m_eff * speed * speed / (16.0 * Y_eff * std::sqrt(r_eff)), 0.4);
}

// Largest overlap that energy allows an undamped Hertz contact reached at relative speed v while
// a constant load F presses along the normal: (8/15) Y* sqrt(r*) d^(5/2) = m* v^2 / 2 + F d.
// Newton from above the root (the left side is convex in d, so the iterates fall monotonically).
inline double hertz_max_overlap_with_load(double m_eff, double Y_eff, double r_eff, double speed, double load) {
    const double c = 8.0 / 15.0 * Y_eff * std::sqrt(r_eff);
    const double e = 0.5 * m_eff * speed * speed;
    double d = hertz_max_overlap(m_eff, Y_eff, r_eff, speed) + std::pow(load / c, 2.0 / 3.0);
    for (int k = 0; k < 60; ++k) {
        const double f = c * d * d * std::sqrt(d) - load * d - e;
        const double df = 2.5 * c * d * std::sqrt(d) - load;
        const double step = f / df;
        d -= step;
        if (std::abs(step) <= 1e-14 * d) break;
    }
    return d;
}

}  // namespace tribo::contact
