#pragma once
// Contact geometry of two spheres, or of a sphere and a wall, for the contact law.
// The contact point is taken in the middle of the overlap, at a distance r - delta/2 from each
// centre along the normal (the lever arm of the contact force's torque).
#include "dem/contact/contact_law.h"

namespace tribo::contact {

// Velocity of a material point at `lever` from a sphere's centre.
inline Vec3 point_velocity(const Vec3& v_centre, const Vec3& omega, const Vec3& lever) {
    return v_centre + omega.cross(lever);
}

struct BodyKinematics {
    Vec3 position;                 // centre at t + dt [m]
    Vec3 velocity_half;            // v(t + dt/2), for the shear spring increment [m/s]
    Vec3 angular_velocity_half;    // [rad/s]
    Vec3 velocity_damping;         // the velocity the dashpots see [m/s]
    Vec3 angular_velocity_damping; // [rad/s]
    double radius;                 // [m]
};

struct ContactGeometry {
    ContactKinematics kinematics;
    Vec3 lever_i;  // from i's centre to the contact point [m]
    Vec3 lever_j;  // from j's centre to the contact point (zero for a wall) [m]
};

// Sphere i against sphere j. Only meaningful when the centres are closer than r_i + r_j.
inline ContactGeometry sphere_sphere_geometry(const BodyKinematics& i, const BodyKinematics& j, double overlap_before,
                                              double dt) {
    ContactGeometry g;
    const Vec3 d = i.position - j.position;
    const double dist = d.norm();
    ContactKinematics& k = g.kinematics;
    k.normal = d / dist;
    k.overlap = i.radius + j.radius - dist;
    k.overlap_before = overlap_before;
    g.lever_i = -(i.radius - 0.5 * k.overlap) * k.normal;
    g.lever_j = (j.radius - 0.5 * k.overlap) * k.normal;
    k.slip_displacement = dt * (point_velocity(i.velocity_half, i.angular_velocity_half, g.lever_i) -
                                point_velocity(j.velocity_half, j.angular_velocity_half, g.lever_j));
    k.relative_velocity = point_velocity(i.velocity_damping, i.angular_velocity_damping, g.lever_i) -
                          point_velocity(j.velocity_damping, j.angular_velocity_damping, g.lever_j);
    return g;
}

// Sphere i against a static wall whose closest point to i's centre is `wall_point` (the wall
// surface, or the surface of a rounded edge) and whose outward normal there is `wall_normal`.
inline ContactGeometry sphere_wall_geometry(const BodyKinematics& i, const Vec3& wall_point, const Vec3& wall_normal,
                                            double overlap_before, double dt) {
    ContactGeometry g;
    ContactKinematics& k = g.kinematics;
    k.normal = wall_normal;
    k.overlap = i.radius - (i.position - wall_point).dot(wall_normal);
    k.overlap_before = overlap_before;
    g.lever_i = -(i.radius - 0.5 * k.overlap) * k.normal;
    g.lever_j = Vec3::Zero();
    k.slip_displacement = dt * point_velocity(i.velocity_half, i.angular_velocity_half, g.lever_i);
    k.relative_velocity = point_velocity(i.velocity_damping, i.angular_velocity_damping, g.lever_i);
    return g;
}

}  // namespace tribo::contact
