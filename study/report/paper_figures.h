#pragma once
// The figures of `tribo paper` as plots::Figure data (pure builders: no files; write_figure
// renders them). Charges are shown in nC (bulk) and pC (particles), areas in mm², surface charge
// densities in µC/m²: units are converted here, at output, and named on the axes.
#include "input/csv_table.h"
#include "plots/figure.h"
#include "study/campaigns/feed_study.h"
#include "study/campaigns/reduced_all.h"
#include "study/core/experiments.h"
#include "verify/convergence.h"
#include "verify/normal_impact.h"

#include <array>
#include <string>
#include <vector>

namespace tribo::study::figures {

// Plot 1: one normal impact, CVODE against the DEM stepper.
plots::Figure contact_overlap(const verify::NormalImpactResult& cvode, const verify::StepperCollisionResult& stepper,
                              const std::string& what);
plots::Figure contact_force(const verify::NormalImpactResult& cvode, const verify::StepperCollisionResult& stepper,
                            const std::string& what);
// Relative error of the summed dA against dt, log-log, one series per study, its fitted order marked.
plots::Figure area_convergence(const std::vector<std::pair<std::string, verify::ConvergenceStudy>>& studies);

// Plot 2 (Fig. 6): one metric of sweep.csv (columns <metric>_mean_*, <metric>_ci95_*) against the pitch,
// each point labelled with its design's complete and clogged runs when the CSV counts them.
plots::Figure sweep_metric(const input::CsvTable& sweep, const std::string& name, const std::string& metric_mean,
                           const std::string& metric_ci, double scale, const std::string& y_label, const std::string& title);

// Plot 3 (Figs. 10, 12-15): bulk charge per sample.
struct BulkRow {
    std::string label;
    bool has_dem = false, has_population = false, has_predictor = false;
    std::array<double, 3> dem{}, population{}, predictor{};   // min, avg, max set [C]
    Experiment experiment;
};
plots::Figure bulk_comparison(const std::string& name, const std::string& title, const std::vector<BulkRow>& rows);

// Plot 4 (Fig. 11): change in surface charge density, (Q/N - q0)/(4 pi r^2), per PTFE size.
struct DensityRow {
    double radius_m = 0.0;
    std::array<double, 3> dem{}, population{};  // [C/m^2]
    bool has_experiment = false;
    double experiment = 0.0, experiment_ci = 0.0;  // [C/m^2]
};
plots::Figure surface_density_change(const std::vector<DensityRow>& rows);

// Plot 5: charge versus time since entry for one species of a sample (avg set): the population
// balance's median and 5-95% and 25-75% bands, and the DEM's particles at their exit.
plots::Figure residence_bands(const SampleSurrogate& s, std::size_t species);

// Plot 6: bulk charge versus feed rate.
plots::Figure feed_rate(const FeedStudyResult& r, const std::string& sample);

}  // namespace tribo::study::figures
