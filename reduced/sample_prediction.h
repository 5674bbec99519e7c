#pragma once
// The population balance's prediction for one sample: for each parameter set, the bulk charge at
// the exit (mean and Monte Carlo standard error over replicate seeds, at the sample's real
// particle counts), and per species the charge versus time since entry (mean and the 5/25/50/75/95%
// quantiles over the particles still inside at that time) and the distribution of exit charges.
// Replicate r uses seed + r for every parameter set (common random numbers across the sets).
#include "reduced/population.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tribo::reduced {

inline constexpr std::array<double, 5> kBandLevels{0.05, 0.25, 0.50, 0.75, 0.95};

struct ChargeBand {                               // one species
    std::vector<double> tau_s;                    // time since entry [s]
    std::vector<int> count;                       // particles (over all replicates) still inside at tau
    std::vector<double> mean_C;
    std::vector<std::array<double, 5>> quantile_C;  // at kBandLevels; NaN where count == 0
};

struct SetPrediction {
    std::string channel;
    std::vector<double> bulk_C;                   // per replicate
    double bulk_mean_C = 0.0, bulk_se_C = 0.0;
    double bulk_sd_C = 0.0;                       // spread of one replicate: what one DEM run's noise should be
    std::vector<ChargeBand> bands;                // per species (empty when no record grid was asked)
    std::vector<double> exit_mean_C;              // per species
    std::vector<std::array<double, 5>> exit_quantile_C;  // per species, at kBandLevels
};

struct SamplePrediction {
    std::vector<SetPrediction> sets;
    long wall_events = 0, pair_events = 0, unmatched_pair_events = 0;  // summed over replicates
};

struct PredictionOptions {
    int replicates = 8;
    std::uint64_t seed = 1;
    std::vector<double> record_tau_s;             // empty: no charge-versus-time bands
    bool exit_distribution = true;                // false: bulk charge only (no per-species exit quantiles)
};

SamplePrediction predict_sample(const PopulationInput& in, const std::vector<model::ChargeChannel>& channels,
                                const PredictionOptions& options);

// An evenly spaced record grid from 0 to the longest residence time of the input, `points` points.
std::vector<double> residence_grid(const PopulationInput& in, int points = 41);

}  // namespace tribo::reduced
