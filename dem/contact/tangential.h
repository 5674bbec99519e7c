#pragma once
// Incremental Mindlin shear spring with the Coulomb limit, paper Eqs. 5 and 6 (reading notes:
// the increment is -S_t times the tangential displacement increment, after rotating the stored
// force into the current contact plane). Pure functions, SI units: written once over lanes
// (lanes.h: one contact per lane, for the engine's batches) with Eigen wrappers for one contact.
#include "dem/contact/lanes.h"

#include <Eigen/Core>
#include <cmath>
#include <Eigen/Geometry>

namespace tribo::contact {

using Vec3 = Eigen::Vector3d;

inline V3<double> to_lanes(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 to_eigen(const V3<double>& v) { return {v.x, v.y, v.z}; }

// Rotation of a stored shear force into the plane normal to the unit `normal`, keeping its
// magnitude (see rotate_into_plane below): zero stays zero, a force along the normal becomes zero.
template <class T> inline V3<T> rotate_into_plane_lanes(const V3<T>& shear_force, const V3<T>& normal) {
    const T zero = broadcast<T>(0.0);
    const T magnitude_sq = squared_norm(shear_force);
    const V3<T> projected = shear_force - dot(shear_force, normal) * normal;
    const T projected_sq = squared_norm(projected);
    const V3<T> rotated = projected * lane_sqrt(magnitude_sq / projected_sq);
    return select(equal(magnitude_sq, zero), shear_force, select(equal(projected_sq, zero), V3<T>{zero, zero, zero}, rotated));
}

template <class T> struct ShearSpringLanes {
    V3<T> force;          // new shear spring force on body i [N]
    MaskOf<T> sliding;    // the Coulomb limit of Eq. 5 was reached
};

// Eq. 6: F_s* = (F_s)_0 - S_t * du_t, then Eq. 5: |F_s| <= mu F_n^h (see update_shear_spring).
template <class T>
inline ShearSpringLanes<T> update_shear_spring_lanes(const V3<T>& rotated_previous, const T& shear_stiffness,
                                                     const V3<T>& tangential_displacement, const T& friction,
                                                     const T& hertz_normal_force) {
    const V3<T> trial = rotated_previous - shear_stiffness * tangential_displacement;  // Eq. 6
    const T limit = friction * hertz_normal_force;
    const T trial_sq = squared_norm(trial);
    const MaskOf<T> sliding = mask_not(less_equal(trial_sq, limit * limit));            // Eq. 5
    return {select(sliding, trial * (limit / lane_sqrt(trial_sq)), trial), sliding};    // Eq. 5, slip or stick
}

// Rotates a stored shear force into the plane normal to `normal` (unit), keeping its magnitude,
// so that a contact plane that turns between steps does not change the spring's stored energy.
inline Vec3 rotate_into_plane(const Vec3& shear_force, const Vec3& normal) {
    return to_eigen(rotate_into_plane_lanes(to_lanes(shear_force), to_lanes(normal)));
}

struct ShearSpringUpdate {
    Vec3 force;    // new shear spring force on body i [N]
    bool sliding;  // true if the Coulomb limit of Eq. 5 was reached
};

// Eq. 6: F_s* = (F_s)_0 - S_t * du_t, then Eq. 5: |F_s| <= mu F_n^h.
// du_t: tangential displacement increment of the contact point of i relative to j over the step [m].
inline ShearSpringUpdate update_shear_spring(const Vec3& rotated_previous, double shear_stiffness,
                                             const Vec3& tangential_displacement, double friction,
                                             double hertz_normal_force) {
    const ShearSpringLanes<double> u = update_shear_spring_lanes(to_lanes(rotated_previous), shear_stiffness,
                                                                 to_lanes(tangential_displacement), friction,
                                                                 hertz_normal_force);  // Eqs. 6, 5
    return {to_eigen(u.force), u.sliding};
}

}  // namespace tribo::contact
