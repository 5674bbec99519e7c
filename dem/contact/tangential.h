#pragma once
// Incremental Mindlin shear spring with the Coulomb limit, paper Eqs. 5 and 6 (reading notes:
// the increment is -S_t times the tangential displacement increment, after rotating the stored
// force into the current contact plane). Pure functions over T (numerics/simd_lanes.h: double, or one
// contact per lane), SI units.
#include "dem/contact/lane_math.h"

namespace tribo::contact {

// The part of v normal to the unit `normal`: v - (v . n) n.
template <class T> inline V3<T> tangential_part(const V3<T>& v, const V3<T>& normal) {
    return v - dot(v, normal) * normal;
}

// Rotates a stored shear force into the plane normal to the unit `normal`, keeping its
// magnitude, so that a contact plane that turns between steps does not change the spring's
// stored energy: zero stays zero, a force along the normal becomes zero.
template <class T> inline V3<T> rotate_into_plane(const V3<T>& shear_force, const V3<T>& normal) {
    const T magnitude_sq = squared_norm(shear_force);
    const V3<T> projected = tangential_part(shear_force, normal);
    const T projected_sq = squared_norm(projected);
    const V3<T> rotated = projected * sqrt(magnitude_sq / projected_sq);
    return where(magnitude_sq == 0.0, shear_force, where(projected_sq == 0.0, zero_vector<T>(), rotated));
}

// Eq. 5, the Coulomb limit of the shear force: mu F_n^h [N].
template <class T> inline T coulomb_limit(const T& friction, const T& hertz_normal_force) {
    return friction * hertz_normal_force;
}

template <class T> struct ShearSpring {
    V3<T> force;        // new shear spring force on body i [N]
    MaskOf<T> sliding;  // the Coulomb limit of Eq. 5 was reached
};

// Eq. 6: F_s* = (F_s)_0 - S_t du_t, then Eq. 5: |F_s| <= limit, on the limit while sliding.
// du_t: tangential displacement increment of i's contact point relative to j's over the step [m].
template <class T>
inline ShearSpring<T> mindlin_spring(const V3<T>& rotated_previous, const T& shear_stiffness,
                                     const V3<T>& tangential_displacement, const T& limit) {
    const V3<T> trial = rotated_previous - shear_stiffness * tangential_displacement;  // Eq. 6
    const T trial_sq = squared_norm(trial);
    const MaskOf<T> sliding = !(trial_sq <= limit * limit);                              // Eq. 5
    return {where(sliding, trial * (limit / sqrt(trial_sq)), trial), sliding};          // Eq. 5, slip or stick
}

}  // namespace tribo::contact
