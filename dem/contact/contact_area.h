#pragma once
// Contact area of a Hertz contact, paper Eq. 11: A = pi r* delta, and its increase over one
// step, dA = max(0, A(t+dt) - A(t)): the area newly touched, which carries charge (Section 2.2,
// Eq. 12). The first step of the contact law (law.h). Pure functions over T (numerics/simd_lanes.h:
// double, or one contact per lane), SI units.
#include "dem/contact/lane_math.h"

#include <numbers>

namespace tribo::contact {

// Eq. 11: A = pi r* delta [m^2]; zero without overlap.
template <class T> inline T contact_area(const T& r_eff, const T& overlap) {
    return where(0.0 < overlap, std::numbers::pi * r_eff * overlap, T{});
}

// dA = max(0, A(t+dt) - A(t)) [m^2]: a shrinking area moves no charge.
template <class T> inline T contact_area_increase(const T& area_before, const T& area_after) {
    return where(area_before < area_after, area_after - area_before, T{});
}

}  // namespace tribo::contact
