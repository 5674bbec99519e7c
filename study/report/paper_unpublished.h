#pragma once
// Section 6 of `tribo paper`: what the paper does not publish. Read from the
// shipped results folder (nothing is rerun): the declared inputs (cases/unpublished.toml), kappa_c
// consistent with our contact areas, the screening (RESULTS/sensitivity, tribo sensitivity), the
// fit against the paper's own simulation (RESULTS/fit, tribo fit), and the comparison with the
// experiments in three columns: literature inputs (RESULTS/samples), calibrated inputs and
// calibrated with their uncertainty (RESULTS/calibrated, tribo dem-results --inputs), with the
// pitch sweep and the bare tube at the calibrated inputs. A part whose folder is missing says
// which command makes it.
#include "io/result_folder.h"
#include "study/core/context.h"

#include <string>

namespace tribo::study {

struct UnpublishedCounts {
    bool calibrated = false, honest = false;  // whether those results were there
    int n = 0;                                // samples with an experiment (with baffle)
    int literature_inside = 0, calibrated_inside = 0, honest_inside = 0;
    bool honest_scaled = false;  // the interval with the fit's CIs scaled by its misfit (RESULTS/fit-scaled/honest), post hoc
    int honest_scaled_inside = 0;
    bool holdup = false;  // the second calibration's comparison (RESULTS/calibrated-holdup)
    int holdup_inside = 0, holdup_honest_inside = 0;
    int bare_tube_n = 0, bare_tube_inside_calibrated = 0;
    bool fit = false;  // the fit's DEM check of the calibration targets (RESULTS/fit/targets_check.csv)
    int fit_rows = 0, fit_pp_inside = 0, fit_ends_within = 0;
    bool fit_holdup = false;  // the second calibration, under a hold-up feed (RESULTS/fit-holdup)
    int fit_holdup_pp_inside = 0, fit_holdup_ends_within = 0;
    double fit_chi2 = 0.0, fit_holdup_chi2 = 0.0;  // the DEM at each fit's values, with the fit's weights
    bool bare_tube_spread = false;  // the bare tube with the inlet's lateral spread (report value)
    int bare_tube_spread_n = 0, bare_tube_spread_inside = 0;
};

std::string unpublished_section(const Context& ctx, const std::string& results, const io::StagedDirectory& dir,
                                UnpublishedCounts& counts);

}  // namespace tribo::study
