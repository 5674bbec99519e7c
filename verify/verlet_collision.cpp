#include "verify/verlet_collision.h"

#include "dem/engine/contact_step.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tribo::verify {

using namespace tribo::contact;
using namespace tribo::engine;

namespace {
// Vertex of the parabola through (-1, a), (0, b), (1, c).
double parabola_vertex(double a, double b, double c) {
    const double curvature = a - 2.0 * b + c;
    return curvature < 0.0 ? b - (c - a) * (c - a) / (8.0 * curvature) : b;
}
}  // namespace

StepperCollisionResult verlet_collision(const StepperCollisionInput& in) {
    if (!(in.dt > 0.0)) throw std::invalid_argument("stepper: dt must be positive");
    if (!(in.phase >= 0.0 && in.phase < 1.0)) throw std::invalid_argument("stepper: phase must lie in [0, 1)");
    const PairParameters& p = in.pair;
    const double inertia_i = sphere_inertia(in.mass_i, in.radius_i);
    const double inertia_j = in.wall ? 0.0 : sphere_inertia(in.mass_j, in.radius_j);
    const Vec3 wall_point = Vec3::Zero(), wall_normal = Vec3::UnitZ();

    // i moves down along z (and along x); j (if a sphere) starts at the origin. Unless j's
    // velocity is given, give j the opposite share of the relative velocity so the centre of
    // mass stays at rest.
    const double touch = in.wall ? in.radius_i : in.radius_i + in.radius_j;
    const double gap = in.phase * in.dt * in.normal_speed;
    const Vec3 v_rel(in.tangential_speed, 0.0, -in.normal_speed);
    const double share_i = in.wall ? 1.0 : in.mass_j / (in.mass_i + in.mass_j);
    SphereMotion bi, bj;
    // Back along the relative velocity by the time to first touch, so that the spheres touch at
    // t_0 on the line of centres along z, as in the CVODE model.
    bi.position = Vec3(-in.phase * in.dt * in.tangential_speed, 0.0, touch + gap);
    if (in.partner_velocity && in.wall) throw std::invalid_argument("stepper: a wall does not move");
    if (in.partner_velocity) {
        bj.velocity = Vec3((*in.partner_velocity)[0], 0.0, (*in.partner_velocity)[1]);
        bi.velocity = bj.velocity + v_rel;
    } else {
        bi.velocity = share_i * v_rel;
        bj.velocity = (share_i - 1.0) * v_rel;  // zero for a wall
    }
    bi.angular_velocity = Vec3(0.0, in.spin_i, 0.0);
    if (!in.wall) bj.angular_velocity = Vec3(0.0, in.spin_j, 0.0);

    ContactHistory history;
    StepperCollisionResult r;
    double prev_overlap = -gap, prev_force = 0.0;
    double before_max[2] = {0.0, 0.0};  // samples before the running maxima, for the parabola
    double max_force_sampled = 0.0;
    double after_max_overlap = -1.0, after_max_force = -1.0;
    bool in_contact = false, ended = false;
    double t_start = 0.0;
    const long max_steps = 100000000;
    Vec3 normal_end = Vec3::UnitZ();

    for (long k = 1; k <= max_steps && !ended; ++k) {
        const double t = k * in.dt;
        drift_and_half_kick(bi, in.dt);
        if (!in.wall) drift_and_half_kick(bj, in.dt);

        const BodyKinematics ki = body_kinematics(bi, in.radius_i);
        double overlap = in.wall ? in.radius_i - bi.position.z()
                                 : in.radius_i + in.radius_j - (bi.position - bj.position).norm();
        Vec3 force = Vec3::Zero(), torque_i = Vec3::Zero(), torque_j = Vec3::Zero();
        double normal_force = 0.0;
        if (overlap > 0.0) {
            ContactStepResult c =
                in.wall ? sphere_wall_contact(ki, wall_point, wall_normal, p, history, in.options, in.dt,
                                              in.dashpot_velocity)
                        : sphere_sphere_contact(ki, body_kinematics(bj, in.radius_j), p, history, in.options, in.dt,
                                                in.dashpot_velocity);
            force = c.forces.on_i;
            torque_i = c.torque_i;
            torque_j = c.torque_j;
            normal_force = c.forces.normal_hertz + c.forces.normal_damping;
            r.delta_area_sum_m2 += c.area_increase;
            normal_end = in.wall ? Vec3(Vec3::UnitZ()) : Vec3((bi.position - bj.position).normalized());
            ++r.steps_in_contact;
        } else {
            history = ContactHistory{};
        }
        set_acceleration_and_half_kick(bi, force / in.mass_i, torque_i / inertia_i, in.dt);
        if (!in.wall) set_acceleration_and_half_kick(bj, -force / in.mass_j, torque_j / inertia_j, in.dt);

        if (in.keep_samples) r.samples.push_back({t, overlap, normal_force});
        if (!in_contact && overlap > 0.0) {
            in_contact = true;
            t_start = t - in.dt * overlap / (overlap - prev_overlap);
        }
        if (in_contact) {
            if (overlap > r.max_overlap_sampled_m) {
                r.max_overlap_sampled_m = overlap;
                before_max[0] = prev_overlap;
                after_max_overlap = -1.0;
            } else if (after_max_overlap < 0.0) {
                after_max_overlap = overlap;
            }
            if (normal_force > max_force_sampled) {
                max_force_sampled = normal_force;
                before_max[1] = prev_force;
                after_max_force = -1.0;
            } else if (after_max_force < 0.0) {
                after_max_force = normal_force;
            }
            if (overlap <= 0.0) {
                ended = true;
                r.contact_time_s = (t - in.dt * overlap / (overlap - prev_overlap)) - t_start;
            }
        }
        prev_overlap = overlap;
        prev_force = normal_force;
    }
    if (!ended) throw std::runtime_error("stepper: the contact did not end");

    r.max_overlap_m = parabola_vertex(before_max[0], r.max_overlap_sampled_m, after_max_overlap);
    r.max_force_m = parabola_vertex(before_max[1], max_force_sampled, after_max_force);
    r.delta_area_interp_m2 = contact_area(p.r_eff, r.max_overlap_m);

    const Vec3 v_after = bi.velocity - bj.velocity;
    for (int d = 0; d < 3; ++d) r.relative_velocity_after[d] = v_after[d], r.velocity_i_after[d] = bi.velocity[d];
    const Vec3 n = normal_end;
    const Vec3 tdir = Vec3::UnitY().cross(n);
    const double vn = v_after.dot(n);
    r.normal_restitution = vn / in.normal_speed;
    r.tangential_restitution = in.tangential_speed != 0.0 ? v_after.dot(tdir) / in.tangential_speed : 0.0;
    r.rebound_spin_i = bi.angular_velocity.y();
    r.rebound_spin_j = in.wall ? 0.0 : bj.angular_velocity.y();
    const double vs = v_after.dot(tdir) - (bi.angular_velocity.y() * in.radius_i + bj.angular_velocity.y() * (in.wall ? 0.0 : in.radius_j));
    r.rebound_angle_contact_deg = std::atan2(vs, vn) * 180.0 / std::numbers::pi;
    return r;
}

}  // namespace tribo::verify
