#pragma once
// What a design study's runs say: per design point the replicates' statistics (complete runs
// only; clogged and other incomplete runs counted, never averaged), and per outcome a Kriging
// response surface over the unit cube of the design variables (numerics/surface/kriging_surface.h)
// with its leave-one-out error beside the replicate scatter; a surface of the clog fraction too.
#include "model/design_spec.h"
#include "numerics/statistics.h"
#include "numerics/surface/kriging_surface.h"
#include "study/design/design_point.h"
#include "study/design/design_runs.h"

#include <memory>
#include <string>
#include <vector>

namespace tribo::study {

struct PointSummary {
    DesignPoint values;
    std::vector<double> unit;  // unit_of(values)
    int runs = 0, complete = 0, clogged = 0;
    std::vector<numerics::MeanCI> stats;  // per outcome, over the complete runs with a finite value
};

// The runs of role "design" grouped by point (n_points points, in order).
std::vector<PointSummary> summarise_points(const model::DesignSpec& s, const std::vector<DesignRun>& runs, int n_points,
                                           std::size_t n_outcomes);

struct OutcomeSurface {
    std::string outcome;
    int points = 0;               // points with a value
    double replicate_sd = 0.0;    // pooled SD of one run about its point's mean
    double replicates = 0.0;      // mean complete replicates per point
    double loo_rmse = 0.0;        // of the point means
    std::shared_ptr<numerics::KrigingSurface> surface;
    numerics::KrigingPrediction predict(const std::vector<double>& unit) const;
};

// The surface of outcome k through the points' means, each with noise variance pooled
// variance / its complete replicates (a nugget of exactly the replicate scatter). Null surface
// (points < 3) if too few points have a value.
OutcomeSurface fit_outcome_surface(const std::vector<PointSummary>& points, std::size_t k, const std::string& name, int seed);

// The clog fraction over replicates, with the binomial variance of an Agresti-Coull estimate
// p~ = (clogged + 1) / (runs + 2), p~ (1 - p~) / runs, as its noise: 0 of 3 is not proof of 0.
OutcomeSurface fit_clog_surface(const std::vector<PointSummary>& points, int seed);

}  // namespace tribo::study
