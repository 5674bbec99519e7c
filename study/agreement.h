#pragma once
// The paper's agreement criteria between a simulated range and an experiment (Section 4), defined
// once for the DEM, the population balance and the predictor:
//   inside:     the experimental average lies inside the simulated range (the paper's criterion);
//   intersects: the experiment's 95% CI overlaps the range (a wider one, reported beside it).
// The range's two ends may come in either order (the paper does not say which set gives which end).
#include <algorithm>

namespace tribo::study {

struct Agreement {
    bool inside = false;
    bool intersects = false;
};

inline Agreement agreement(double experiment, double ci95, double end_a, double end_b) {
    const double lo = std::min(end_a, end_b), hi = std::max(end_a, end_b);
    return {experiment >= lo && experiment <= hi, experiment + ci95 >= lo && experiment - ci95 <= hi};
}

// Counts over rows that have an experiment.
struct AgreementCount {
    int n = 0, inside = 0, intersects = 0;
    void add(const Agreement& a) { ++n, inside += a.inside, intersects += a.intersects; }
};

}  // namespace tribo::study
