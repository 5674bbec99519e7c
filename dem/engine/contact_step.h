#pragma once
// One contact evaluated inside a velocity Verlet step (step 4 of Fig. 1) for a single contact:
// the geometry and the contact law (law.h, T = double), the same code the engine's SIMD blocks
// run in lanes. Used by verify/'s two-body stepper and the tests.
#include "dem/contact/law.h"
#include "dem/engine/verlet.h"

namespace tribo::engine {

using ContactStepResult = contact::ContactResult<double>;

// Kinematics of a body while it holds v(t + dt/2) and a(t) (between steps 3 and 5 of Fig. 1).
inline contact::BodyKinematics body_kinematics(const SphereMotion& s, double radius) {
    using numerics::to_v3;
    return {to_v3(s.position),     to_v3(s.velocity),           to_v3(s.angular_velocity),
            to_v3(s.acceleration), to_v3(s.angular_acceleration), radius};
}

// Sphere i on sphere j; call only while they overlap.
inline ContactStepResult sphere_sphere_contact(const contact::BodyKinematics& i, const contact::BodyKinematics& j,
                                               const contact::PairParameters& p, contact::ContactHistory& h,
                                               const contact::ContactOptions& options, double dt,
                                               contact::DashpotVelocity mode) {
    return contact::contact_law(p, contact::sphere_sphere_geometry(i, j, dt, mode), h, options);
}

// Sphere i on a static wall (closest wall point and outward normal); call only while they overlap.
inline ContactStepResult sphere_wall_contact(const contact::BodyKinematics& i, const Vec3& wall_point,
                                             const Vec3& wall_normal, const contact::PairParameters& p,
                                             contact::ContactHistory& h, const contact::ContactOptions& options,
                                             double dt, contact::DashpotVelocity mode) {
    return contact::contact_law(p, contact::sphere_wall_geometry(i, numerics::to_v3(wall_point), numerics::to_v3(wall_normal), dt, mode), h, options);
}

}  // namespace tribo::engine
