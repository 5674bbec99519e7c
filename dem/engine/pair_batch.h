#pragma once
// Sphere-sphere contacts evaluated several at a time (lanes.h: one contact per SIMD lane; four
// with AVX2 when the processor has it, else two with SSE2; eight with AVX-512 on request) with the same kernels as one contact
// (contact_step.h), so every contact's result is bit-identical to sphere_sphere_contact(). The
// engine fills a block with overlapping pairs, evaluates it here, then books the contacts one by
// one in pair order (forces, events, observers).
#include "dem/contact/contact_law.h"
#include "dem/contact/options.h"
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

// Lanes to use for a requested count (EngineSettings::lanes): 2 when asked for, or when the
// processor lacks AVX2; 4 when asked for, or when it lacks AVX-512F; else 8 (with the lanes'
// inputs read as 4x4 transposes, eight lanes measured ~10% faster than four on the dense bed of
// `tribo bench dem`: `--lanes` compares them).
int pair_block_lanes(int requested);

// Evaluates the block's n contacts `lanes` (from pair_block_lanes) at a time: results and
// histories as sphere_sphere_contact() gives them.
void evaluate_pair_block(PairBlock& b, int lanes, const SphereMotion* motion, const double* radius,
                         const contact::ContactOptions& options, double dt, contact::DashpotVelocity mode);

}  // namespace tribo::engine
