// The lane kernels pass 256- and 512-bit vectors between functions inlined into the AVX2 and
// AVX-512 paths of lane_block.h only (flatten); GCC's note that such calls would change the ABI
// without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "dem/engine/pair_batch.h"

#include "dem/contact/law.h"
#include "dem/engine/lane_block.h"

namespace tribo::engine {

namespace {

using numerics::V3;

// Contacts m, m+1, ..., m+W-1 of the block in the W lanes of T; lanes past the block's end
// repeat its last contact and are not written back.
struct Kernel {
    template <class T, int W>
    [[gnu::always_inline]] static void run(PairBlock& b, int m, const SphereMotion* motion, const double* radius,
                                           const contact::ContactOptions& options, double dt, contact::DashpotVelocity mode);
};

template <class T, int W>
[[gnu::always_inline]] inline void Kernel::run(PairBlock& b, int m, const SphereMotion* motion, const double* radius,
                                               const contact::ContactOptions& options, double dt,
                                               contact::DashpotVelocity mode) {
    const lane_block::Gather<T, W> in(m, b.n);
    // The geometry first, then the coefficients and histories it does not need (read in that
    // order, so that fewer values are alive at once). g is not const on purpose: GCC 12 keeps a
    // const local struct in memory (its scalar replacement refuses "a store to a read-only decl",
    // the returned geometry being built in place), and the law then copies it through the stack,
    // some 60 more stack accesses in the AVX2 kernel and 31 instead of 24.5 ns per contact.
    contact::ContactGeometry<T> g =
        contact::sphere_sphere_geometry(in.body(motion, radius, b.i), in.body(motion, radius, b.j), dt, mode);
    const contact::Coefficients<T> p = in.coefficients(b.params);
    contact::History<T> h = in.history(b.history);
    const contact::ContactResult<T> r = contact::contact_law(p, g, h, options);

    lane_block::put3(b.tix, b.tiy, b.tiz, m, r.torque_i);
    lane_block::put3(b.tjx, b.tjy, b.tjz, m, r.torque_j);
    lane_block::put3(b.nx, b.ny, b.nz, m, r.normal);
    lane_block::store_common<T, W>(b, m, r, h);
}

}  // namespace

void evaluate_pair_block(PairBlock& b, LanePath path, const SphereMotion* motion, const double* radius,
                         const contact::ContactOptions& options, double dt, contact::DashpotVelocity mode) {
    lane_block::evaluate_block<Kernel>(b, path, motion, radius, options, dt, mode);
}

}  // namespace tribo::engine
