// The lane kernels pass 256- and 512-bit vectors between functions inlined into the AVX2 and
// AVX-512 paths of lane_block.h only (flatten); GCC's note that such calls would change the ABI
// without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "dem/engine/wall_batch.h"

#include "dem/contact/law.h"
#include "dem/engine/lane_block.h"

namespace tribo::engine {

namespace {

using numerics::V3;

// Contacts m, ..., m+W-1 of the block in the W lanes of T; lanes past the block's end repeat
// its last contact and are not written back.
struct Kernel {
    template <class T, int W>
    [[gnu::always_inline]] static void run(WallBlock& b, int m, const SphereMotion* motion, const double* radius,
                                           const contact::ContactOptions& options, double dt, contact::DashpotVelocity mode);
};

template <class T, int W>
[[gnu::always_inline]] inline void Kernel::run(WallBlock& b, int m, const SphereMotion* motion, const double* radius,
                                               const contact::ContactOptions& options, double dt,
                                               contact::DashpotVelocity mode) {
    const lane_block::Gather<T, W> in(m, b.n);
    const V3<T> point{in.lanes([&](int k) { return b.px[k]; }), in.lanes([&](int k) { return b.py[k]; }),
                      in.lanes([&](int k) { return b.pz[k]; })};
    const V3<T> normal{in.lanes([&](int k) { return b.nx[k]; }), in.lanes([&](int k) { return b.ny[k]; }),
                       in.lanes([&](int k) { return b.nz[k]; })};
    // The geometry first, then what it does not need; g not const (both as in pair_batch.cpp).
    contact::ContactGeometry<T> g = contact::sphere_wall_geometry(in.body(motion, radius, b.slot), point, normal, dt, mode);
    const contact::Coefficients<T> p = in.coefficients(b.params);
    contact::History<T> h = in.history(b.history);
    const contact::ContactResult<T> r = contact::contact_law(p, g, h, options);

    lane_block::put3(b.tx, b.ty, b.tz, m, r.torque_i);
    lane_block::store_common<T, W>(b, m, r, h);
}

}  // namespace

void evaluate_wall_block(WallBlock& b, LanePath path, const SphereMotion* motion, const double* radius,
                         const contact::ContactOptions& options, double dt, contact::DashpotVelocity mode) {
    lane_block::evaluate_block<Kernel>(b, path, motion, radius, options, dt, mode);
}

}  // namespace tribo::engine
