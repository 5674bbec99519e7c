#pragma once
// Sphere-sphere contacts evaluated several at a time (numerics/simd_lanes.h: one contact per SIMD lane; the
// instruction sets and lane counts are in lane_path.h) with
// the same kernels as one contact (contact_step.h), so every contact's result is bit-identical
// to sphere_sphere_contact(). The
// engine fills a block with overlapping pairs, evaluates it here, then books the contacts one by
// one in pair order (forces, events, observers).
#include "dem/contact/law.h"
#include "dem/contact/options.h"
#include "dem/engine/lane_path.h"
#include "dem/engine/verlet.h"

namespace tribo::engine {

struct PairBlock {
    static constexpr int capacity = 64;  // a multiple of every lane width
    int n = 0;
    // Inputs: slots (i < j), each pair's parameters and its history (updated in place).
    int i[capacity], j[capacity];
    const contact::PairParameters* params[capacity];
    contact::ContactHistory* history[capacity];
    // Results, one array per component (so that a vector of lanes is one store).
    double fx[capacity], fy[capacity], fz[capacity];     // force on i [N]
    double tix[capacity], tiy[capacity], tiz[capacity];  // torque on i [N m]
    double tjx[capacity], tjy[capacity], tjz[capacity];  // torque on j [N m]
    double nx[capacity], ny[capacity], nz[capacity];     // unit normal from j to i
    double vx[capacity], vy[capacity], vz[capacity];     // relative velocity of the contact points [m/s]
    double overlap[capacity], area[capacity], area_increase[capacity], approach_speed[capacity];
    double damping_power[capacity], friction_work[capacity], stiffness_work[capacity];

    Vec3 force_on_i(int m) const { return {fx[m], fy[m], fz[m]}; }
    Vec3 torque_i(int m) const { return {tix[m], tiy[m], tiz[m]}; }
    Vec3 torque_j(int m) const { return {tjx[m], tjy[m], tjz[m]}; }
    Vec3 normal(int m) const { return {nx[m], ny[m], nz[m]}; }
};

// Evaluates the block's n contacts on the given SIMD path (a supported one: lane_path.h):
// results and histories as sphere_sphere_contact() gives them.
void evaluate_pair_block(PairBlock& b, LanePath path, const SphereMotion* motion, const double* radius,
                         const contact::ContactOptions& options, double dt, contact::DashpotVelocity mode);

}  // namespace tribo::engine
