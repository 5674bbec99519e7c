#pragma once
// One contact evaluated inside a velocity Verlet step (step 4 of Fig. 1), the same for the DEM
// engine and for verify/'s two-body stepper: geometry, the contact law, the torques, and the
// contact-area bookkeeping A = pi r* delta, dA = max(0, A(t+dt) - A(t)) (Section 2.2).
#include "dem/contact/kinematics.h"
#include "dem/engine/verlet.h"

namespace tribo::engine {

struct ContactStepResult {
    contact::ContactForces forces;
    Vec3 torque_i = Vec3::Zero();  // [N m]
    Vec3 torque_j = Vec3::Zero();
    double overlap = 0.0;          // [m]
    double area = 0.0;             // A(t + dt) [m^2]
    double area_increase = 0.0;    // dA of this step [m^2]
    Vec3 normal = Vec3::UnitZ();   // from j (or the wall) towards i
    double approach_speed = 0.0;   // -v_rel . n, > 0 while approaching [m/s]
    Vec3 relative_velocity = Vec3::Zero();  // of i's contact point relative to j's [m/s]
};

// Kinematics of a body while it holds v(t + dt/2) and a(t) (between steps 3 and 5 of Fig. 1).
inline contact::BodyKinematics body_kinematics(const SphereMotion& s, double radius) {
    return {s.position, s.velocity, s.angular_velocity, s.acceleration, s.angular_acceleration, radius};
}

// One contact per lane (lanes.h); ContactStepResult is its Eigen view for one contact.
template <class T> struct LaneStepResult {
    contact::LaneForces<T> forces;
    contact::V3<T> torque_i, torque_j;
    T overlap, area, area_increase;
    contact::V3<T> normal;
    T approach_speed;
    contact::V3<T> relative_velocity;
};

template <class T>
inline LaneStepResult<T> finish_contact_lanes(const contact::LaneGeometry<T>& g, const contact::LaneCoefficients<T>& p,
                                              contact::LaneHistory<T>& h, const contact::ContactOptions& options) {
    using contact::dot;
    LaneStepResult<T> r;
    const T area_before = contact::contact_area_lanes(p.r_eff, h.overlap);
    r.forces = contact::evaluate_contact_lanes(p, g.kinematics, h, options);
    r.overlap = g.kinematics.overlap;
    r.area = contact::contact_area_lanes(p.r_eff, r.overlap);
    r.area_increase = contact::contact_area_increase_lanes(area_before, r.area);
    // Levers along n: l_i n x F_t and l_j n x (-F_t).
    const contact::V3<T> n_cross_f = contact::cross(g.kinematics.normal, r.forces.tangential);
    r.torque_i = dot(g.lever_i, g.kinematics.normal) * n_cross_f;
    r.torque_j = -dot(g.lever_j, g.kinematics.normal) * n_cross_f;
    r.normal = g.kinematics.normal;
    r.approach_speed = -dot(g.kinematics.relative_velocity, g.kinematics.normal);
    r.relative_velocity = g.kinematics.relative_velocity;
    return r;
}

inline ContactStepResult finish_contact(const contact::ContactGeometry& g, const contact::PairParameters& p,
                                        contact::ContactHistory& h, const contact::ContactOptions& options) {
    using contact::to_eigen;
    using contact::to_lanes;
    const contact::LaneGeometry<double> gl{{to_lanes(g.kinematics.normal), g.kinematics.overlap,
                                            g.kinematics.overlap_before, to_lanes(g.kinematics.slip_displacement),
                                            to_lanes(g.kinematics.relative_velocity)},
                                           to_lanes(g.lever_i),
                                           to_lanes(g.lever_j)};
    contact::LaneHistory<double> hl{to_lanes(h.shear_spring), h.overlap, h.shear_compliance};
    const LaneStepResult<double> l = finish_contact_lanes(gl, contact::lane_coefficients(p), hl, options);
    h.shear_spring = to_eigen(hl.shear_spring);
    h.overlap = hl.overlap;
    h.shear_compliance = hl.shear_compliance;
    ContactStepResult r;
    const contact::LaneForces<double>& f = l.forces;
    r.forces = {to_eigen(f.on_i), f.normal_hertz,  f.normal_damping, to_eigen(f.tangential),
                f.sliding,        f.damping_power, f.friction_work,  f.stiffness_work};
    r.torque_i = to_eigen(l.torque_i);
    r.torque_j = to_eigen(l.torque_j);
    r.overlap = l.overlap;
    r.area = l.area;
    r.area_increase = l.area_increase;
    r.normal = to_eigen(l.normal);
    r.approach_speed = l.approach_speed;
    r.relative_velocity = to_eigen(l.relative_velocity);
    return r;
}

// Sphere i on sphere j; call only while they overlap.
inline ContactStepResult sphere_sphere_contact(const contact::BodyKinematics& i, const contact::BodyKinematics& j,
                                               const contact::PairParameters& p, contact::ContactHistory& h,
                                               const contact::ContactOptions& options, double dt,
                                               contact::DashpotVelocity mode) {
    return finish_contact(contact::sphere_sphere_geometry(i, j, h.overlap, dt, mode), p, h, options);
}

// Sphere i on a static wall (closest wall point and outward normal); call only while they overlap.
inline ContactStepResult sphere_wall_contact(const contact::BodyKinematics& i, const Vec3& wall_point,
                                             const Vec3& wall_normal, const contact::PairParameters& p,
                                             contact::ContactHistory& h, const contact::ContactOptions& options,
                                             double dt, contact::DashpotVelocity mode) {
    return finish_contact(contact::sphere_wall_geometry(i, wall_point, wall_normal, h.overlap, dt, mode), p, h, options);
}

}  // namespace tribo::engine
