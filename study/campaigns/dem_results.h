#pragma once
// The DEM results that `tribo paper` reads (shipped in cases/dem-results, or made afresh by
// `tribo paper --fresh`): every sample of cases/samples (tribo dem --all), the pitch sweep
// (tribo sweep), and 0.794 mm PTFE at several feed rates (tribo dem --feed-rate), keeping per run
// only the compact files the reduced model and the report need:
//   samples/<id>-<condition>/{particles,contact_stats,dA_distribution,summary}.csv, charge.txt,
//                           case.toml, run.toml;  samples/comparison.{csv,txt}
//   bare-tube/<id>-no-baffle-lateral-<v>mm_s/ (as samples), bare_tube.{csv,txt}: the no-baffle
//                           samples with the inlet's lateral spread at its declared range's ends and middle
//   sweep/{sweep,welch}.csv, sweep.txt, case.toml, run.toml
//   feed/ptfe-0.794-feed-<F>/ (as samples)
// The raw event logs stay out (0.5 MB per run): `tribo dem CASE --out DIR` writes them.
#include "study/core/context.h"


#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace tribo::study {

struct DemResultsOptions {
    std::string out;
    int jobs = 0;
    bool quiet = false;
    std::vector<double> feeds_per_s{23, 46, 76, 107, 150};
    // Declared input values for every run (tribo fit's calibrated_inputs.toml); empty: the
    // defaults (the literature column). With CIs in the file, samples/ also gets the honest
    // interval (comparison_honest.csv, .txt).
    std::string inputs_file;
    bool near_field = true;  // false: every run without Eq. 22's near field (study/job/input_runs.h says why)
};

// Writes the folder atomically (staged, renamed when complete).
void produce_dem_results(const Context& ctx, const DemResultsOptions& o, const std::atomic<bool>* stop);

// The feed-rate runs' folders under a results folder, in feed order.
std::vector<std::string> feed_run_dirs(const std::string& results_dir);

}  // namespace tribo::study
