#pragma once
// `tribo bench scale`: how cost grows with size, reported, never a target.
//   (a) our engine on the dense-bed workload of `tribo bench dem` (PTFE r = 1.59 mm, mu 0.3,
//       e 0.5, dt 3.76e-6 s) at about 3e3, 3e4 and 1e5 particles: hexagonal layers in a cylinder
//       whose radius grows as sqrt(N / 3000) from 9.5 mm (the same bed height), released onto its
//       floor, 3000 steps untimed (the layers close into a bed), then `steps` timed steps; one core.
//   (b) with the LIGGGHTS engine: the large case (cases/scale/large-column.toml, 1e5 particles
//       generated above the baffle in a long collar) for `steps` steps from its release, on 1 rank
//       and, under mpiexec -n 2, on 2 ranks; particle-steps/s, the parallel efficiency
//       T_1 / (N T_N) with our per-step bookkeeping included, and resident memory per particle.
#include "study/core/context.h"

#include <string>

namespace tribo::bench {
struct BenchScaleOptions {
    long steps = 1000;
    std::string large_case;  // default: CASES/scale/large-column.toml
    bool no_liggghts = false;
    bool quiet = false;
};

void run_bench_scale(const study::Context& ctx, const BenchScaleOptions& o);
}  // namespace tribo::bench
