#pragma once
// Sphere-sphere contacts evaluated several at a time (lanes.h: one contact per SIMD lane; four
// with AVX2 when the processor has it, else two with SSE2; eight with AVX-512 on request) with
// the same kernels as one contact (contact_step.h), so every contact's result is bit-identical
// to sphere_sphere_contact(). The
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
// processor lacks AVX2; 8 when asked for and it has AVX-512F; else 4. Four is the default even
// with AVX-512: on this project's Xeon (Skylake-SP), 512-bit arithmetic lowers the core's clock
// for the whole step, and `tribo bench dem --lanes 4|8` measured four lanes 18% faster on the
// charger and 11% on the dense bed (2026-12-16). Processors without that clock penalty may
// prefer eight.
int pair_block_lanes(int requested);

// Evaluates the block's n contacts `lanes` (from pair_block_lanes) at a time: results and
// histories as sphere_sphere_contact() gives them.
void evaluate_pair_block(PairBlock& b, int lanes, const SphereMotion* motion, const double* radius,
                         const contact::ContactOptions& options, double dt, contact::DashpotVelocity mode);

}  // namespace tribo::engine
