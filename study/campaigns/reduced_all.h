#pragma once
// `tribo reduced --all --dem DIR`: the population balance for every sample of cases/samples beside
// the DEM (DIR: a folder written by `tribo dem --all`, or the shipped cases/dem-results/samples)
// and the experiment; a prediction interval from the parameters' confidence intervals; a check
// of the surrogate's assumptions against the DEM's per-particle records; and the
// linear-combination predictor of Section 5.2 for every mixture (and the five-part mixture)
// from the DEM's SSSS results, beside Table 9.
#include "io/table.h"
#include "model/dem_case.h"
#include "reduced/dem_statistics.h"
#include "reduced/exchange_moments.h"
#include "reduced/parameter_sampling.h"
#include "reduced/predictor.h"
#include "reduced/sample_prediction.h"
#include "study/core/experiments.h"

#include <string>
#include <vector>

namespace tribo::study {

struct ReducedAllOptions {
    std::string cases_dir, dem_dir;
    int replicates = 8;               // Monte Carlo replicates per sample (standard error)
    long seed = 1;
    int interval_draws = 200;         // parameter draws of the prediction interval
    int grid_points = 41;             // record points of charge versus time since entry
};

struct DemParticle {                  // one particle of the DEM run, for the plots
    int species = 0;
    double residence_s = 0.0;
    std::vector<double> exit_C;       // per channel
};

struct SampleSurrogate {
    model::DemCase c;
    std::string dem_dir;
    reduced::PopulationInput input;
    reduced::SamplePrediction prediction;   // min, avg, max
    std::vector<double> moments_bulk_C;     // moment equations (mean field, CVODE), per set
    reduced::PredictionInterval interval;
    reduced::DemBulk dem;
    std::vector<DemParticle> dem_particles;
    Experiment experiment;
    double dem_wall_s = 0.0;
    // Assumption check: per-particle particle-wall dA over its residence, DEM against surrogate.
    double dem_pw_dA_mean = 0.0, dem_pw_dA_cv = 0.0, pop_pw_dA_mean = 0.0, pop_pw_dA_cv = 0.0;
};

struct MixturePrediction {
    std::string id;
    reduced::Prediction prediction;
    Experiment experiment;
};

struct ReducedAllResult {
    std::vector<SampleSurrogate> samples;
    std::vector<MixturePrediction> mixtures;
    io::Table surrogate;      // population balance against the DEM and the experiment
    io::Table interval;       // prediction intervals against the experiment
    io::Table assumptions;    // per-particle wall dA: DEM against surrogate
    io::Table predictor;      // linear combination against the experiment
    int rows = 0, rows_beyond_3sigma = 0, rows_beyond_3se = 0, rows_smaller = 0;  // smaller: |surrogate| < |DEM|
    int mixtures_with_experiment = 0, mixtures_inside = 0, mixtures_intersect = 0;
    int interval_with_experiment = 0, interval_inside = 0;
};

ReducedAllResult reduced_all(const ReducedAllOptions& o);

// One sample, as `tribo reduced CASE --dem DIR` runs it (the interval only when draws > 0): DIR
// must hold a run of CASE, and the declared inputs that run took from a study or an inputs file
// are in force (study/core/dem_case_match.h); s.c is the case so resolved.
SampleSurrogate reduce_sample(const model::DemCase& c, const std::string& dem_dir, const input::CsvTable& experiments,
                              const ReducedAllOptions& o);

// The sample's charge-versus-residence bands as a CSV.
io::CsvRows bands_csv(const SampleSurrogate& s);
// The distribution of exit charges per sample, species and set (mean and quantiles) as a CSV.
io::CsvRows exit_distribution_csv(const std::vector<SampleSurrogate>& samples);

}  // namespace tribo::study
