#pragma once
// The benchmarks' own materials and contact settings (a fixed workload, so figures compare
// across versions), independent of cases/: PTFE spheres of radius 1.59 mm on PTFE and on aluminium, mu = 0.3 and e = 0.5 for
// every pair, dt = 3.76e-6 s. Shared by `tribo bench dem` and `tribo bench kernels`.
#include "model/material.h"

namespace tribo::bench {
inline const model::Material ptfe{"PTFE", 0.5e9, 0.46, 2200.0};
inline const model::Material aluminium{"Aluminium", 69e9, 0.33, 2700.0};
constexpr double radius_m = 1.59e-3, dt_s = 3.76e-6, friction = 0.3, restitution = 0.5;
}  // namespace tribo::bench
