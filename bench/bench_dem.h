#pragma once
// `tribo bench dem`: fixed DEM workloads on one core, printing particle-steps per second and
// contacts per second, and (when LIGGGHTS is installed) the same workloads run by LIGGGHTS in
// the same session, so the ratio is measured side by side.
//   (a) charger: 300 PTFE spheres r = 1.59 mm placed without overlap in r < 9.4 mm,
//       55 < z < 145 mm, moving down at 0.08 m/s through the 270 deg baffle (z 0-45 mm, 1 mm) in
//       the tube onto a plane at z = -30 mm; dt = 3.76e-6 s; 40 000 steps.
//   (b) dense bed: 3000 such spheres settled in a cylinder of radius 9.5 mm on a plane
//       (settling not timed); 10 000 steps at the same dt.
#include "study/core/context.h"

#include <string>

namespace tribo::bench {
struct BenchDemOptions {
    std::string workload = "all";
    bool no_liggghts = false;
    std::string decks;
    bool quiet = false;
    std::string bed_cache;
    long steps = 0;
    int lanes = 0;
    int repeat = 3;
};

void run_bench_dem(const study::Context& ctx, const BenchDemOptions& o);
}
