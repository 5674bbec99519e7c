#pragma once
// A prediction interval from the parameters' confidence intervals (beyond the paper's min/max
// corners). The paper's min and max sets hold each parameter at a bound of its 95% confidence
// interval (Table 3 notes). Each draw takes every parameter independently from a split normal
// with its mode at the avg value and, on each side, the standard deviation that puts that side's
// bound at 1.96 sigma; charging efficiencies are cut at zero. Each draw also takes new event
// seeds, so the interval holds parametric and sampling uncertainty together. Independence of the
// parameters is an assumption: the published tables give no covariances.
#include "reduced/population.h"

#include <cstdint>
#include <vector>

#include <gsl/gsl_rng.h>

namespace tribo::reduced {

// lo, avg, hi: the min, avg and max sets of one sample (same species and pairs).
model::ChargeChannel sample_parameter_set(const model::ChargeChannel& lo, const model::ChargeChannel& avg,
                                             const model::ChargeChannel& hi, gsl_rng* rng);

struct PredictionInterval {
    double low_C = 0.0, median_C = 0.0, high_C = 0.0;  // quantiles of the bulk charge at (1-level)/2, 1/2, (1+level)/2
    double level = 0.95;
    int draws = 0;
};

// channels: the sample's min, avg and max sets, in that order.
PredictionInterval prediction_interval(const PopulationInput& in, const std::vector<model::ChargeChannel>& channels,
                                       int draws, std::uint64_t seed, double level = 0.95);

}  // namespace tribo::reduced
