#pragma once
// Sphere-wall contacts evaluated several at a time, as pair_batch.h does for sphere-sphere ones
// (numerics/simd_lanes.h: one contact per SIMD lane, on the path of lane_path.h), with the same
// kernels as one contact, so every result is bit-identical to sphere_wall_contact(). The engine
// queries the walls (the tube a batch at a time, tube_batch.h), fills a block with the
// overlapping ones, evaluates it here, then books them in its usual order.
#include "dem/contact/law.h"
#include "dem/contact/options.h"
#include "dem/engine/lane_path.h"
#include "dem/engine/verlet.h"

namespace tribo::engine {

struct WallBlock {
    static constexpr int capacity = 64;  // a multiple of every lane width
    int n = 0;
    // Inputs: the sphere's slot, the wall's closest point and outward unit normal there, the
    // particle-wall parameters and the contact's history (updated in place).
    int slot[capacity];
    double px[capacity], py[capacity], pz[capacity];  // wall point [m]
    double nx[capacity], ny[capacity], nz[capacity];  // wall normal, towards the centre
    const contact::PairParameters* params[capacity];
    contact::ContactHistory* history[capacity];
    // Results, one array per component.
    double fx[capacity], fy[capacity], fz[capacity];     // force on the sphere [N]
    double tx[capacity], ty[capacity], tz[capacity];     // torque on the sphere [N m]
    double vx[capacity], vy[capacity], vz[capacity];     // velocity of its contact point [m/s]
    double overlap[capacity], area[capacity], area_increase[capacity], approach_speed[capacity];
    double damping_power[capacity], friction_work[capacity], stiffness_work[capacity];

    Vec3 force(int m) const { return {fx[m], fy[m], fz[m]}; }
    Vec3 torque(int m) const { return {tx[m], ty[m], tz[m]}; }
    Vec3 normal(int m) const { return {nx[m], ny[m], nz[m]}; }
};

// Evaluates the block's n contacts on the given SIMD path (a supported one: lane_path.h):
// results and histories as sphere_wall_contact() gives them.
void evaluate_wall_block(WallBlock& b, LanePath path, const SphereMotion* motion, const double* radius,
                         const contact::ContactOptions& options, double dt, contact::DashpotVelocity mode);

}  // namespace tribo::engine
