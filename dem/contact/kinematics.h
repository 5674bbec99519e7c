#pragma once
// Contact geometry of two spheres, or of a sphere and a wall: the first step of the contact law
// (law.h), computed once per contact. Over T (numerics/simd_lanes.h: double, or one contact per lane).
// The contact point is taken in the middle of the overlap, at a distance r - delta/2 from each
// centre along the normal (the lever arm of the contact force's torque).
#include "dem/contact/lane_math.h"
#include "dem/contact/options.h"

#include <Eigen/Core>

namespace tribo::contact {

using Vec3 = Eigen::Vector3d;

// Geometry and kinematics of one contact at the end of a step.
template <class T> struct ContactGeometry {
    V3<T> normal;              // unit normal pointing from body j (or the wall) towards body i
    T overlap;                 // delta > 0 [m]
    V3<T> slip_displacement;   // displacement of i's contact point relative to j's over the step [m]
    V3<T> relative_velocity;   // velocity of i's contact point relative to j's, for the dashpots [m/s]
    V3<T> lever_i, lever_j;    // from i's (j's) centre to the contact point (lever_j zero for a wall) [m]
};

// A body in the middle of a velocity Verlet step (between steps 3 and 5 of Fig. 1): it holds
// x(t + dt), v(t + dt/2) and a(t). The geometry reads a body through the accessors below, in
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
// One body (the engine's scalar path, verify's stepper, tests): {x, v, omega, a, alpha, r}.
using BodyKinematics = LaneBody<double>;

// Sphere i against sphere j. Only meaningful when the centres are closer than r_i + r_j.
template <class Body, class T = typename Body::Lanes>
inline ContactGeometry<T> sphere_sphere_geometry(const Body& i, const Body& j, double dt, DashpotVelocity mode) {
    ContactGeometry<T> g;
    const V3<T> d = i.position() - j.position();
    const T dist = sqrt(squared_norm(d));
    g.normal = d / dist;
    g.overlap = i.radius() + j.radius() - dist;
    const T li = -(i.radius() - 0.5 * g.overlap), lj = j.radius() - 0.5 * g.overlap;
    g.lever_i = li * g.normal;
    g.lever_j = lj * g.normal;
    // Both levers lie along n: v_i + w_i x (l_i n) - v_j - w_j x (l_j n) = v_i - v_j + (l_i w_i - l_j w_j) x n.
    const V3<T> v_half = i.velocity_half() - j.velocity_half() +
                         cross(li * i.angular_velocity_half() - lj * j.angular_velocity_half(), g.normal);
    // The dashpots see v(t + dt/2) (Fig. 1) or the full-step estimate v(t) + a(t) dt =
    // v(t + dt/2) + a(t) dt/2 (options.h); the shear spring's increment always uses v(t + dt/2) dt.
    // (Written out rather than through a shared helper taking a_rel as a lambda: that one cost
    // the AVX2 kernels about 50 more register spills.)
    g.slip_displacement = broadcast<T>(dt) * v_half;
    if (mode == DashpotVelocity::half_step) {
        g.relative_velocity = v_half;
    } else {
        const V3<T> a_rel = i.acceleration() - j.acceleration() +
                            cross(li * i.angular_acceleration() - lj * j.angular_acceleration(), g.normal);
        g.relative_velocity = v_half + broadcast<T>(0.5 * dt) * a_rel;
    }
    return g;
}

// Sphere i against a static wall whose closest point to i's centre is `wall_point` (the wall
// surface, or the surface of a rounded edge) and whose outward normal there is `wall_normal`
template <class Body, class T = typename Body::Lanes>
inline ContactGeometry<T> sphere_wall_geometry(const Body& i, const V3<T>& wall_point, const V3<T>& wall_normal,
                                               double dt, DashpotVelocity mode) {
    ContactGeometry<T> g;
    g.normal = wall_normal;
    g.overlap = i.radius() - dot(i.position() - wall_point, wall_normal);
    g.lever_i = -(i.radius() - 0.5 * g.overlap) * g.normal;
    g.lever_j = zero_vector<T>();
    // Velocity of i's contact point, and for the full-step estimate its acceleration likewise.
    const V3<T> v_half = i.velocity_half() + cross(i.angular_velocity_half(), g.lever_i);
    g.slip_displacement = broadcast<T>(dt) * v_half;
    if (mode == DashpotVelocity::half_step) {
        g.relative_velocity = v_half;
    } else {
        const V3<T> a_rel = i.acceleration() + cross(i.angular_acceleration(), g.lever_i);
        g.relative_velocity = v_half + broadcast<T>(0.5 * dt) * a_rel;
    }
    return g;
}

}  // namespace tribo::contact
