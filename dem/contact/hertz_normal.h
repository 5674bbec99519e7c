#pragma once
// Hertz normal contact, paper Eq. 2, with the overlap delta > 0 while in contact
// (the paper's contact gap delta_c is -delta). Pure functions, SI units.
#include "dem/contact/lanes.h"

#include <cmath>
#include <numbers>

namespace tribo::contact {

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

// Contact area A = pi r* delta [m^2] (Section 2.2, after Eq. 12); T: double or lanes (lanes.h).
template <class T> inline T contact_area_lanes(const T& r_eff, const T& overlap) {
    const T zero = broadcast<T>(0.0);
    return select(less(zero, overlap), broadcast<T>(std::numbers::pi) * r_eff * overlap, zero);
}
inline double contact_area(double r_eff, double overlap) { return contact_area_lanes(r_eff, overlap); }

// Area increase over one step, dA = max(0, A(t+dt) - A(t)) (reading notes, Charging).
template <class T> inline T contact_area_increase_lanes(const T& area_before, const T& area_after) {
    return select(less(area_before, area_after), area_after - area_before, broadcast<T>(0.0));
}
inline double contact_area_increase(double area_before, double area_after) {
    return contact_area_increase_lanes(area_before, area_after);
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
