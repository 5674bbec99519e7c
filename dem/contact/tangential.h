#pragma once
// Incremental Mindlin shear spring with the Coulomb limit, paper Eqs. 5 and 6 (reading notes:
// the increment is -S_t times the tangential displacement increment, after rotating the stored
// force into the current contact plane). Pure functions on Eigen vectors, SI units.
#include <Eigen/Core>
#include <cmath>
#include <Eigen/Geometry>

namespace tribo::contact {

using Vec3 = Eigen::Vector3d;

// Rotates a stored shear force into the plane normal to `normal` (unit), keeping its magnitude,
// so that a contact plane that turns between steps does not change the spring's stored energy.
inline Vec3 rotate_into_plane(const Vec3& shear_force, const Vec3& normal) {
    const double magnitude_sq = shear_force.squaredNorm();
    if (magnitude_sq == 0.0) return shear_force;
    Vec3 projected = shear_force - shear_force.dot(normal) * normal;
    const double projected_sq = projected.squaredNorm();
    if (projected_sq == 0.0) return Vec3::Zero();
    return projected * std::sqrt(magnitude_sq / projected_sq);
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
    const Vec3 trial = rotated_previous - shear_stiffness * tangential_displacement;  // Eq. 6
    const double limit = friction * hertz_normal_force;
    const double trial_sq = trial.squaredNorm();
    if (trial_sq <= limit * limit) return {trial, false};                           // Eq. 5, stick
    return {trial * (limit / std::sqrt(trial_sq)), true};                            // Eq. 5, slip
}

}  // namespace tribo::contact
