// The lane kernels pass 256- and 512-bit vectors between functions inlined into the AVX2 and
// AVX-512 paths of lane_block.h only (flatten); GCC's note that such calls would change the ABI
// without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "dem/engine/tube_batch.h"

#include "dem/engine/lane_block.h"
#include "dem/engine/walls.h"

namespace tribo::engine {

namespace {

// Queries m, ..., m+W-1 in the W lanes of T, by Tube::closest_point over T with rho from
// numerics::hypot_common (std::hypot's operations); a lane outside hypot's common range (on the
// axis, or at extreme magnitudes) is answered by query_tube.
struct Kernel {
    template <class T, int W>
    [[gnu::always_inline]] static void run(TubeBatch& b, int m, const geometry::Tube& tube) {
        const lane_block::Gather<T, W> in(m, b.n);
        const T x = in.lanes([&](int k) { return b.x[k]; }), y = in.lanes([&](int k) { return b.y[k]; }),
                z = in.lanes([&](int k) { return b.z[k]; });
        numerics::MaskOf<T> ok;
        const T rho = numerics::hypot_common(x, y, ok);
        const geometry::TubeClosestPointLanes<T> c = tube.closest_point(numerics::V3<T>{x, y, z}, rho);
        lane_block::put(b.distance, m, c.surface_distance);
        lane_block::put3(b.px, b.py, b.pz, m, c.point);
        lane_block::put3(b.nx, b.ny, b.nz, m, c.normal);
        for (int l = 0; l < W && m + l < b.n; ++l) {
            const int k = m + l;
            if (ok[l]) {
                b.part[k] = static_cast<int>(c.below[l] ? geometry::TubePart::BottomRim
                                             : c.above[l] ? geometry::TubePart::TopRim
                                                          : geometry::TubePart::Wall);
                continue;
            }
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
