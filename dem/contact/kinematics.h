#pragma once
// Contact geometry of two spheres, or of a sphere and a wall, for the contact law.
// The contact point is taken in the middle of the overlap, at a distance r - delta/2 from each
// centre along the normal (the lever arm of the contact force's torque).
#include "dem/contact/contact_law.h"
#include "dem/contact/options.h"

namespace tribo::contact {

// Velocity of a material point at `lever` from a sphere's centre.
inline Vec3 point_velocity(const Vec3& v_centre, const Vec3& omega, const Vec3& lever) {
    return v_centre + omega.cross(lever);
}

// A body in the middle of a velocity Verlet step (between steps 3 and 5 of Fig. 1): it holds
// x(t + dt), v(t + dt/2) and a(t). A view on the integrator's state, not a copy.
struct BodyKinematics {
    const Vec3& position;              // [m]
    const Vec3& velocity_half;         // v(t + dt/2) [m/s]
    const Vec3& angular_velocity_half; // [rad/s]
    const Vec3& acceleration;          // a(t) [m/s^2]
    const Vec3& angular_acceleration;  // [rad/s^2]
    double radius;                     // [m]
};

struct ContactGeometry {
    ContactKinematics kinematics;
    Vec3 lever_i;  // from i's centre to the contact point [m]
    Vec3 lever_j;  // from j's centre to the contact point (zero for a wall) [m]
};

// The dashpots see v(t + dt/2) (Fig. 1) or the full-step estimate v(t) + a(t) dt =
// v(t + dt/2) + a(t) dt/2 (options.h); the shear spring's increment always uses v(t + dt/2) dt.
inline void set_velocities(ContactKinematics& k, const Vec3& v_half_rel, const Vec3& a_rel, double dt,
                           DashpotVelocity mode) {
    k.slip_displacement = dt * v_half_rel;
    k.relative_velocity = mode == DashpotVelocity::half_step ? v_half_rel : Vec3(v_half_rel + 0.5 * dt * a_rel);
}

// Bodies and geometry over lanes (lanes.h), one contact per lane; the Eigen views above and
// below wrap them for one contact. The geometry reads a body through the accessors below, in
// the order position, radius, velocities, accelerations: the engine's gathered bodies
// (engine/lane_block.h) have the same accessors and load their lanes only when first asked,
// which keeps fewer values alive at once (fewer register spills) than loading all upfront.
template <class T> struct LaneBody {
    using Lanes = T;
    V3<T> x, v_half, w_half, a, alpha;  // position, v(t + dt/2), omega(t + dt/2), a(t), alpha(t)
    T r;                                // radius
    const V3<T>& position() const { return x; }
    const V3<T>& velocity_half() const { return v_half; }
    const V3<T>& angular_velocity_half() const { return w_half; }
    const V3<T>& acceleration() const { return a; }
    const V3<T>& angular_acceleration() const { return alpha; }
    const T& radius() const { return r; }
};
template <class T> struct LaneGeometry {
    LaneKinematics<T> kinematics;
    V3<T> lever_i, lever_j;
};

// Sphere i against sphere j. Only meaningful when the centres are closer than r_i + r_j.
// Leaves k.overlap_before to the caller (the contact's history, read once the geometry is done).
template <class Body, class T = typename Body::Lanes>
inline LaneGeometry<T> sphere_sphere_geometry_lanes(const Body& i, const Body& j, double dt, DashpotVelocity mode) {
    LaneGeometry<T> g;
    const T half = broadcast<T>(0.5);
    const V3<T> d = i.position() - j.position();
    const T dist = lane_sqrt(squared_norm(d));
    LaneKinematics<T>& k = g.kinematics;
    k.normal = d / dist;
    k.overlap = i.radius() + j.radius() - dist;
    const T li = -(i.radius() - half * k.overlap), lj = j.radius() - half * k.overlap;
    g.lever_i = li * k.normal;
    g.lever_j = lj * k.normal;
    // Both levers lie along n: v_i + w_i x (l_i n) - v_j - w_j x (l_j n) = v_i - v_j + (l_i w_i - l_j w_j) x n.
    const V3<T> v_half = i.velocity_half() - j.velocity_half() +
                         cross(li * i.angular_velocity_half() - lj * j.angular_velocity_half(), k.normal);
    k.slip_displacement = broadcast<T>(dt) * v_half;
    if (mode == DashpotVelocity::half_step) {
        k.relative_velocity = v_half;
    } else {
        // The full-step estimate v(t + dt/2) + a(t) dt/2 (set_velocities).
        const V3<T> a_rel = i.acceleration() - j.acceleration() +
                            cross(li * i.angular_acceleration() - lj * j.angular_acceleration(), k.normal);
        k.relative_velocity = v_half + broadcast<T>(0.5 * dt) * a_rel;
    }
    return g;
}

inline LaneBody<double> lane_body(const BodyKinematics& b) {
    return {to_lanes(b.position),     to_lanes(b.velocity_half),        to_lanes(b.angular_velocity_half),
            to_lanes(b.acceleration), to_lanes(b.angular_acceleration), b.radius};
}

inline ContactKinematics to_eigen(const LaneKinematics<double>& k) {
    ContactKinematics e;
    e.normal = to_eigen(k.normal);
    e.overlap = k.overlap;
    e.overlap_before = k.overlap_before;
    e.slip_displacement = to_eigen(k.slip_displacement);
    e.relative_velocity = to_eigen(k.relative_velocity);
    return e;
}

inline ContactGeometry sphere_sphere_geometry(const BodyKinematics& i, const BodyKinematics& j, double overlap_before,
                                              double dt, DashpotVelocity mode) {
    LaneGeometry<double> g = sphere_sphere_geometry_lanes(lane_body(i), lane_body(j), dt, mode);
    g.kinematics.overlap_before = overlap_before;
    return {to_eigen(g.kinematics), to_eigen(g.lever_i), to_eigen(g.lever_j)};
}

// Sphere i against a static wall whose closest point to i's centre is `wall_point` (the wall
// surface, or the surface of a rounded edge) and whose outward normal there is `wall_normal`.
// Leaves k.overlap_before to the caller, as sphere_sphere_geometry_lanes does.
template <class Body, class T = typename Body::Lanes>
inline LaneGeometry<T> sphere_wall_geometry_lanes(const Body& i, const V3<T>& wall_point, const V3<T>& wall_normal,
                                                  double dt, DashpotVelocity mode) {
    LaneGeometry<T> g;
    LaneKinematics<T>& k = g.kinematics;
    const T zero = broadcast<T>(0.0);
    k.normal = wall_normal;
    k.overlap = i.radius() - dot(i.position() - wall_point, wall_normal);
    g.lever_i = -(i.radius() - broadcast<T>(0.5) * k.overlap) * k.normal;
    g.lever_j = V3<T>{zero, zero, zero};
    // Velocity of i's contact point (point_velocity), and for the full-step estimate its
    // acceleration likewise (set_velocities).
    const V3<T> v_half = i.velocity_half() + cross(i.angular_velocity_half(), g.lever_i);
    k.slip_displacement = broadcast<T>(dt) * v_half;
    if (mode == DashpotVelocity::half_step) {
        k.relative_velocity = v_half;
    } else {
        const V3<T> a_rel = i.acceleration() + cross(i.angular_acceleration(), g.lever_i);
        k.relative_velocity = v_half + broadcast<T>(0.5 * dt) * a_rel;
    }
    return g;
}

inline ContactGeometry sphere_wall_geometry(const BodyKinematics& i, const Vec3& wall_point, const Vec3& wall_normal,
                                            double overlap_before, double dt, DashpotVelocity mode) {
    LaneGeometry<double> g = sphere_wall_geometry_lanes(lane_body(i), to_lanes(wall_point), to_lanes(wall_normal), dt, mode);
    g.kinematics.overlap_before = overlap_before;
    return {to_eigen(g.kinematics), to_eigen(g.lever_i), to_eigen(g.lever_j)};
}

}  // namespace tribo::contact
