#pragma once
// `tribo paper --out DIR`: the main job. In one go: the verification suite, the calibration, the
// DEM results (shipped in cases/dem-results, or rerun with --fresh), the population balance for
// every sample with its prediction intervals, the linear-combination predictor, and the feed-rate
// study; written as DIR/report.md (every comparison as a table, with the agreement counts, and
// the figures embedded), DIR/*.csv and DIR/figures/. The folder is staged and replaces DIR only
// when complete.
#include "study/core/context.h"

#include <atomic>
#include <string>

namespace tribo::study {

struct PaperOptions {
    std::string out = "results";
    std::string dem_results;     // default: CASES/dem-results
    bool fresh = false;          // rerun the DEM first (into DIR/dem-results)
    bool quiet = false;
    long seed = 1;               // of the population balance
    int replicates = 8;
    int interval_draws = 200;
    int jobs = 0;
};

struct PaperSummary {
    int dem_samples = 0, dem_inside = 0, dem_intersect = 0;
    int calibrated_inside = -1, honest_inside = -1;  // -1: no calibrated results shipped (Section 6)
    int predictor_mixtures = 0, predictor_inside = 0, predictor_intersect = 0;
    int interval_samples = 0, interval_inside = 0;
    int surrogate_rows = 0, surrogate_beyond_3se = 0;
    int calibration_checks = 0, calibration_pass = 0;
    int figures = 0;
    double wall_s = 0.0;
};

PaperSummary run_paper(const PaperOptions& o, const Context& ctx, const std::atomic<bool>* stop);

}  // namespace tribo::study
