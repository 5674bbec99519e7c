#pragma once
// The pitch sweep: one case run at several pitch angles with several seeds each; per design the
// mean over runs of the run figures with 95% CIs (runs are the independent samples), and Welch
// t-tests between designs. Runs go to a pool of worker threads; each run is independent and
// deterministic, so the number of threads does not change any number.
#include "study/context.h"
#include "study/dem_job.h"

#include <cstdint>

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

struct DesignResult {
    double pitch_deg;
    std::vector<records::RunSummary> runs;
    std::vector<double> wall_seconds;
};

std::vector<DesignResult> run_sweep(const model::DemCase& base, const SweepSettings& s,
                                    const std::atomic<bool>* stop);

// The Fig. 6 table, the Welch tests and the conclusions, as text; and the CSV.
std::string sweep_report(const std::vector<DesignResult>& d);
std::string sweep_csv(const std::vector<DesignResult>& d);
std::string welch_csv(const std::vector<DesignResult>& d);
// run.toml of a sweep: program, version, command line and the seeds used.
std::string sweep_provenance(const Context& ctx, std::uint64_t first_seed, int replicates);

}  // namespace tribo::study
