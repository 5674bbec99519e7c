// The lane kernels pass 256- and 512-bit vectors between functions inlined into the AVX2 and
// AVX-512 paths of lane_block.h only (flatten); GCC's note that such calls would change the ABI
// without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "dem/engine/tube_batch.h"

#include "dem/engine/lane_block.h"
#include "dem/engine/walls.h"

namespace tribo::engine {

namespace {

using contact::broadcast;
using contact::less;
using contact::MaskOf;

// Queries m, ..., m+W-1 in the W lanes of T. The operations of Tube::closest_point for a centre
// inside the tube (z_bottom <= z <= z_top), where the closest point is R e at the centre's
// height and the contact surface is the cylinder:
//   rho = hypot(x, y), e = (x, y, 0) / rho, q = (R e_x, R e_y, z), n = (p - q) / |p - q|,
//   distance = R - rho.
struct Kernel {
    template <class T, int W>
    [[gnu::always_inline]] static void run(TubeBatch& b, int m, const geometry::Tube& tube) {
        const lane_block::Gather<T, W> in(m, b.n);
        const T x = in.lanes([&](int k) { return b.x[k]; }), y = in.lanes([&](int k) { return b.y[k]; }),
                z = in.lanes([&](int k) { return b.z[k]; });
        const T radius = broadcast<T>(tube.radius());
        MaskOf<T> ok;
        const T rho = contact::lane_hypot_common(x, y, ok);  // > 0 where ok
        const T qx = radius * (x / rho), qy = radius * (y / rho);
        const T dx = x - qx, dy = y - qy, dz = z - z;  // dz = +0, as p_z - clamp(p_z) inside
        const T dist = contact::lane_sqrt(dx * dx + dy * dy + dz * dz);
        ok = contact::mask_and(ok, contact::mask_and(contact::less_equal(broadcast<T>(tube.z_bottom()), z),
                                                     contact::less_equal(z, broadcast<T>(tube.z_top()))));
        ok = contact::mask_and(ok, less(broadcast<T>(1e-15), dist));  // Tube's kTinyDistance
        lane_block::put(b.distance, m, radius - rho);
        lane_block::put(b.px, m, qx);
        lane_block::put(b.py, m, qy);
        lane_block::put(b.pz, m, z);
        lane_block::put(b.nx, m, dx / dist);
        lane_block::put(b.ny, m, dy / dist);
        lane_block::put(b.nz, m, dz / dist);
        for (int l = 0; l < W && m + l < b.n; ++l) {
            const int k = m + l;
            b.part[k] = static_cast<int>(geometry::TubePart::Wall);
            if (ok[l]) continue;
            const WallQuery q = query_tube(tube, Vec3(b.x[k], b.y[k], b.z[k]));
            b.distance[k] = q.surface_distance;
            store_point_and_normal(b, k, q);
            b.part[k] = q.part;
        }
    }
};

}  // namespace

void query_tube_batch(const geometry::Tube& tube, TubeBatch& b, LanePath path) {
    lane_block::evaluate_block<Kernel>(b, path, tube);
}

}  // namespace tribo::engine
