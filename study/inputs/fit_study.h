#pragma once
// `tribo fit --targets FILE`: at most four declared unpublished inputs calibrated against the
// paper's own simulation outputs (simulation_calibration.csv: per case the sorted ends of the
// simulated bulk-charge range over the min/max parameter sets, and PP/PW with its 95% CI) —
// never against experiments, so that they stay an independent test of the model.
//
// Per case and point the model is one DEM run of that sample at those input values: its outputs
// are the sorted ends of [bulk(min set), bulk(max set)] and PP/PW. The default method fits a
// quadratic response surface to the runs of a Sobol' design (numerics/least_squares.h) and the
// weighted least squares on it, then runs the DEM once more at the optimum as the check. Every
// run is cached per case (DIR.cache/), so an interrupted fit resumes from the runs done.
//
// Target uncertainties: PP/PW its CI / 1.96; a range end the rounding of its printed value (Table 9
// prints three significant digits in nC: a uniform error of half the last digit, sd = 0.005 nC /
// sqrt(3)); the model's own noise enters through the surface's residual (or, direct, the run's
// standard errors: study/job/input_runs.h).
#include "model/calibration_target.h"
#include "numerics/least_squares.h"
#include "study/core/context.h"
#include "study/job/input_runs.h"

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace tribo::study {

// The figures of case `case_id` at the given input values (the DEM by default; a test's stand-in).
using CaseModel = std::function<RunFigures(const std::string& case_id, const std::map<std::string, double>& values)>;

struct FitSettings {
    std::string targets_path;
    std::vector<std::string> inputs;  // declared input names, 1 to 4
    std::string method = "surface";   // surface | direct
    int points = 0;                   // surface design points; 0: 3 x the quadratic's terms
    int jobs = 0;
    std::string out;                  // result folder; its runs are cached in OUT.cache/
    bool quiet = false;
    bool near_field = true;           // false: the runs leave out Eq. 22's near field (input_runs.h)
    // The covariance times chi^2/dof when that exceeds 1, with Student's t (numerics/least_squares.h):
    // the CIs of a model that does not fit its targets within their uncertainties widen by the misfit.
    bool scale_covariance = false;
    std::string check_file;           // --check FILE: no fit, the targets at FILE's values (run_check)
    std::string fixed_file;           // --fixed FILE: these declared values (readings too) in every run, not fitted
    std::string command_line;
};

struct FitRow {  // one target case at the fitted values (the check run)
    model::CalibrationTarget target;
    double low_C = 0.0, high_C = 0.0, pp_over_pw = 0.0, pp_over_pw_se = 0.0;
    bool pp_inside_ci() const;          // |PP/PW - target| <= the target's CI half-width
    double end_error(bool high) const;  // relative error of a sorted end: (model - paper) / |paper|
    bool ends_within_25pct() const;     // both sorted ends within 25% (the calibration's acceptance figure)
};

// The rows as fit.txt tables them, with the two acceptance counts (PP/PW inside its CI, ends
// within 25%); and as targets_check.csv
// (read by tribo paper), whose comment says what the values were (`at`).
std::string targets_rows_text(const std::vector<FitRow>& rows);
std::string targets_check_csv(const std::vector<FitRow>& rows, const std::string& at);

struct FitOutcome {
    numerics::FitResult fit;              // on the surface (or direct)
    std::map<std::string, std::string> fixed;  // --fixed: name -> value as written (a reading by its choice)
    std::vector<numerics::InputRange> ranges;
    std::vector<FitRow> rows;             // the DEM at the fitted values
    std::vector<std::vector<double>> design;  // unit coordinates (surface method)
    std::vector<std::vector<double>> design_outputs;
    double surface_loo_rms_max_rel = 0.0; // largest leave-one-out RMS / output scale (surface quality)
    int runs = 0;                         // DEM runs made (not from the cache)
    std::vector<std::string> incomplete_runs;  // "case at values: why" of every incomplete run met (left out)
    bool near_field = true;
    bool scale_covariance = false;
    double wall_s = 0.0;
};

// The outputs of the model per case, in the targets' order: range low, range high, PP/PW.
std::vector<numerics::Target> fit_targets(const std::vector<model::CalibrationTarget>& t);

FitOutcome run_fit(const Context& ctx, const FitSettings& s, const CaseModel& model, const std::atomic<bool>* stop);

// The DEM as a CaseModel: the sample case of cases_dir/samples/<case_id>.toml at `values`.
CaseModel dem_case_model(const std::string& cases_dir, const std::atomic<bool>* stop, bool near_field = true);

// `tribo fit`: runs the fit and writes its result folder (fit.csv, residuals.csv,
// leave_one_out.csv, correlation.csv, design_runs.csv, calibrated_inputs.toml, fit.txt, run.toml).
void write_fit(const Context& ctx, const FitSettings& s, const std::atomic<bool>* stop);

// fit.txt: the fitted values with CIs, residuals, leave-one-out, correlation and the two
// acceptance counts (PP/PW inside its CI, ends within 25%).
std::string fit_text(const FitOutcome& o);

// `tribo fit --check FILE`: no fit; every target case once at the declared input values of FILE
// (an input overlay, input/unpublished.h: numbers, and readings by name; the rest at their
// declared defaults), against the targets with the fit's own weights, so that an alternative
// (another reading, insertion mode or value) is judged on the fit's scale: its rows, the two
// counts and chi^2 = sum ((model - target) / s)^2, s^2 = sigma_target^2 + sigma_run^2.
struct CheckOutcome {
    std::vector<FitRow> rows;
    double chi2 = 0.0;
    std::vector<double> case_chi2;  // each row's three terms (the rows' order)
    std::size_t targets = 0;
    double wall_s = 0.0;
};
CheckOutcome run_check(const Context& ctx, const FitSettings& s, const std::map<std::string, double>& values,
                       const CaseModel& model, const std::atomic<bool>* stop);
// Writes check.txt, targets_check.csv, the FILE as inputs.toml and run.toml (the DEM by default).
void write_check(const Context& ctx, const FitSettings& s, const std::atomic<bool>* stop);
void write_check(const Context& ctx, const FitSettings& s, const CaseModel& model, const std::atomic<bool>* stop);

}  // namespace tribo::study
