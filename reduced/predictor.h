#pragma once
// The linear-combination predictor of Section 5.2: a mixture's bulk charge is the count-weighted
// sum over its species of (initial charge + charge change per particle), the charge change taken
// from the single-species, single-size results; min and max from the min and max sets.
#include <string>
#include <vector>

namespace tribo::reduced {

struct PredictorTerm {
    std::string species;
    int count = 0;
    double initial_charge_C = 0.0;     // q0 per particle in the mixture
    double charge_change_C[3] = {0, 0, 0};  // per particle, from the SSSS result: min, avg, max sets
};

struct Prediction {
    double bulk_C[3];  // min, avg, max
    double low_C() const;
    double high_C() const;
};

Prediction predict_bulk_charge(const std::vector<PredictorTerm>& terms);

}  // namespace tribo::reduced
