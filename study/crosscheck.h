#pragma once
// The cross-check of our whole DEM by LIGGGHTS (issue 16, item 2): the same case on both
// engines over seeds, until every quantity's 95% CI half-width is under the target fraction of its
// mean (or the seed limit), then per quantity the two means, their difference and the combined
// half-width sqrt(h_tribo^2 + h_liggghts^2). The five quantities per case: the particle-wall and
// particle-particle area rates, the residence time, the hold-up (means over a run's particles or
// samples) and the avg-set bulk charge; each seed gives one value of each, so the CIs are over
// seeds (Student t), never over the correlated particles of one run.
// Under `mpiexec -n N` the seeds are shared out over the ranks (each runs its own on one core);
// rank 0 writes. Both engines run without the near field (the LIGGGHTS engine has none).
#include "study/context.h"

#include <atomic>
#include <string>
#include <vector>

namespace tribo::study {

struct CrosscheckSettings {
    std::vector<std::string> cases;   // case files (default: ssss-ptfe-1.59 and msss-ptfe-pvc)
    int min_seeds = 4;                // per case and engine before the CIs are looked at
    int max_seeds = 40;
    double target_fraction = 0.05;    // CI half-width over |mean|
    double mesh_step_deg = 3.0;       // the baffle mesh LIGGGHTS gets (slices and face steps)
    std::string out;
    std::string command_line;
    bool quiet = false;
};

struct CrosscheckRow {
    std::string case_name, quantity, unit;
    double tribo_mean, tribo_half, liggghts_mean, liggghts_half;
    int tribo_n, liggghts_n;
    double difference() const { return liggghts_mean - tribo_mean; }
    double combined_half() const;
    bool agree() const;
};

// Runs the cross-check and writes OUT/crosscheck.{csv,txt}, OUT/runs.csv and OUT/run.toml
// (rank 0); the runs so far are cached in OUT.cache/runs.csv after every round, and a restart with
// the same OUT resumes from them. Returns the rows (rank 0; empty on the other ranks).
std::vector<CrosscheckRow> write_crosscheck(const Context& ctx, const CrosscheckSettings& s, const std::atomic<bool>* stop);

}  // namespace tribo::study
