#pragma once
// The bare tube of Table 8 with a lateral spread at the inlet: the paper's inlet moves
// straight down, so a sphere falls through the tube without baffle touching nothing and the
// neutralised PTFE samples never charge, while Table 8 measures -0.14 to -1.36 nC. Each
// no-baffle sample runs again with the declared input inlet_lateral_speed at the low end, the
// middle and the high end of its declared range (cases/unpublished.toml). The middle is the
// report's value, chosen in the declaration before any run, never to match Table 8; the ends
// show how far the unpublished inlet alone can move the bare-tube charge.
#include "io/table.h"
#include "study/campaigns/dem_all.h"

#include <atomic>
#include <string>
#include <vector>

namespace tribo::study {

struct BareTubeRun {
    SampleResult s;               // the no-baffle sample at this inlet
    double lateral_speed = 0.0;   // sd of each horizontal inlet velocity component [m/s]
    std::string role;             // "low end", "report value (middle)", "high end"
};

// The no-baffle samples among `samples` (run_all_samples) at the three inlet spreads. `out`, if
// not empty, receives one result folder per run: <out>/<id>-no-baffle-lateral-<v>mm_s.
std::vector<BareTubeRun> run_bare_tube(const std::vector<SampleResult>& samples, const std::string& out, int jobs, bool quiet,
                                       const std::atomic<bool>* stop);

// The DEM's min/avg/max bulk charge per run beside Table 8, and the count of experimental
// averages inside the range at the report value.
io::Table bare_tube_table(const std::vector<BareTubeRun>& runs);

}  // namespace tribo::study
