#include "reduced/predictor.h"

#include <algorithm>

namespace tribo::reduced {

Prediction predict_bulk_charge(const std::vector<PredictorTerm>& terms) {
    Prediction p{{0.0, 0.0, 0.0}};
    for (const PredictorTerm& t : terms)
        for (int k = 0; k < 3; ++k) p.bulk_C[k] += t.count * (t.initial_charge_C + t.charge_change_C[k]);  // Sec. 5.2
    return p;
}

double Prediction::low_C() const { return std::min({bulk_C[0], bulk_C[1], bulk_C[2]}); }
double Prediction::high_C() const { return std::max({bulk_C[0], bulk_C[1], bulk_C[2]}); }

}  // namespace tribo::reduced
