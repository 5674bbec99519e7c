#pragma once
// The pitch sweep: one case run at several pitch angles with several seeds each; per design the
// mean over runs of the run figures with 95% CIs (runs are the independent samples), and Welch
// t-tests between designs. Runs go to a pool of worker threads; each run is independent and
// deterministic, so the number of threads does not change any number.
#include "study/core/context.h"
#include "study/job/dem_job.h"
#include "study/job/run_outcomes.h"

#include <cstdint>
#include <map>

#include <string>
#include <vector>

namespace tribo::study {

struct SweepSettings {
    std::vector<double> pitches_deg{180, 270, 360, 450, 540};
    int replicates = 6;
    int jobs = 0;  // 0: hardware threads
    std::string out;
    bool quiet = false;
    std::string command_line;
};

// A design's runs in replicate order. An incomplete run (RunSummary::incomplete: clogged, time
// limit, particles left inside or never fed) is kept here, counted and listed by the reports,
// and left out of every mean, CI and test.
struct DesignResult {
    double pitch_deg;
    std::vector<records::RunSummary> runs;
    std::vector<double> wall_seconds;
    std::vector<std::uint64_t> seeds;  // of each run
    std::vector<RunOutcomes> outcomes;  // of each run: charge, throughput, hold-up (study/job/run_outcomes.h)
    int complete_runs() const;
    int clogged_runs() const;
};

// The sweep's base case (the case file at `path`) with declared input values in force (an
// inputs file's, e.g. tribo fit's calibrated_inputs.toml). A calibrated feed (feed_rate,
// feed_mode or target_holdup among `values`) is fitted to the samples' streams of 0.794-1.59 mm
// spheres; it clogs the sweep's 3.18 mm spheres, so it is replaced by the sweep's own declared
// feed, the [inputs] of `sweep_feed_file` (cases/fits/sweep-feed.toml, with its reason).
model::DemCase sweep_base_case(const std::string& path, std::map<std::string, double> values, const std::string& source,
                               const std::string& sweep_feed_file);

std::vector<DesignResult> run_sweep(const model::DemCase& base, const SweepSettings& s,
                                    const std::atomic<bool>* stop);

// The Fig. 6 table (with each design's clogged and other incomplete runs), the list of the runs
// left out, the Welch tests and the conclusions, as text; and the CSV (runs, runs_averaged,
// clogged_runs, incomplete_runs per design; means over the averaged runs, empty without one).
std::string sweep_report(const std::vector<DesignResult>& d);
std::string sweep_csv(const std::vector<DesignResult>& d);
std::string welch_csv(const std::vector<DesignResult>& d);
// The design outcomes per design (study/job/run_outcomes.h): bulk charge, per-species mean q/m,
// the q/m contrast and overlap of a two-species mixture, throughput and hold-up in steady state,
// each as mean +- 95% CI over the complete runs, with the clogged runs counted. As text for
// people (one table per parameter set; nC, uC/kg) and as CSV (every outcome, SI units and kg/h).
// Beside sweep.txt and sweep.csv, which they leave as they are.
std::string sweep_outcomes_report(const std::vector<DesignResult>& d);
std::string sweep_outcomes_csv(const std::vector<DesignResult>& d);
// run.toml of a sweep: program, version, command line and the seeds used.
std::string sweep_provenance(const Context& ctx, std::uint64_t first_seed, int replicates);

}  // namespace tribo::study
