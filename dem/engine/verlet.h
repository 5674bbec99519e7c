#pragma once
// Velocity Verlet for rigid spheres, the paper's Fig. 1 (after Holm):
//   2. x(t+dt) = x(t) + v(t) dt + a(t) dt^2 / 2
//   3. v(t+dt/2) = v(t) + a(t) dt / 2
//   4. a(t+dt) from the forces at x(t+dt)
//   5. v(t+dt) = v(t+dt/2) + a(t+dt) dt / 2
// The same steps, with the angular velocity and the torque, for rotation (a sphere needs no
// orientation for its contacts). Pure functions on one body, SI units.
#include "dem/contact/options.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tribo::engine {

using Vec3 = Eigen::Vector3d;

// Fifteen doubles and one of padding, 32-byte aligned: the contact kernels read a body as four
// aligned 4-double rows (engine/lane_block.h).
struct alignas(32) SphereMotion {
    Vec3 position = Vec3::Zero();          // [m]
    Vec3 velocity = Vec3::Zero();          // [m/s]
    Vec3 angular_velocity = Vec3::Zero();  // [rad/s]
    Vec3 acceleration = Vec3::Zero();          // a(t) from the last force evaluation [m/s^2]
    Vec3 angular_acceleration = Vec3::Zero();  // [rad/s^2]
    double padding = 0.0;                      // unused
};

// Steps 2 and 3: drift the position and give the first half kick.
inline void drift_and_half_kick(SphereMotion& s, double dt) {
    s.position += s.velocity * dt + 0.5 * dt * dt * s.acceleration;
    s.velocity += 0.5 * dt * s.acceleration;
    s.angular_velocity += 0.5 * dt * s.angular_acceleration;
}

// Step 5: store a(t+dt) and give the second half kick.
inline void set_acceleration_and_half_kick(SphereMotion& s, const Vec3& acceleration, const Vec3& angular_acceleration,
                                           double dt) {
    s.acceleration = acceleration;
    s.angular_acceleration = angular_acceleration;
    s.velocity += 0.5 * dt * acceleration;
    s.angular_velocity += 0.5 * dt * angular_acceleration;
}

}  // namespace tribo::engine
