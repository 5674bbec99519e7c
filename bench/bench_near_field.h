#pragma once
// `tribo bench near-field`: what the near field of Eq. 22 costs. Every shipped sample case
// (cases/samples) and the pitch sweep's five pitches, each run by `tribo dem`'s job with the near
// field and without it (--no-near-field), alternating, `repeats` times, one core: the median wall
// time of each and their ratio (the target is at most 1.3), the median of the run-by-run ratios,
// and the near field's effect on the bulk charge. The sweep's own case has no [charging] section
// (the near field does nothing there), so its pitches are applied to the charged sample
// ssss-ptfe-1.59. Figures only, no asserts.
#include "study/core/context.h"

#include <string>
#include <vector>

namespace tribo::bench {
struct BenchNearFieldOptions {
    int repeats = 3;
    bool quick = false;              // three workloads: ssss-ptfe-1.59, msss-ptfe-pa66 and ssss-ptfe-1.59 at 450 deg
    std::vector<std::string> only;   // workloads whose name contains one of these (empty: all)
    bool quiet = false;
};

void run_bench_near_field(const study::Context& ctx, const BenchNearFieldOptions& o);
}
