#pragma once
// The agreement criteria between a simulated range and an experiment (Sec. 5.1), defined once for
// the DEM, the population balance and the predictor:
//   inside:     the experimental average lies inside the simulated range (the stricter; the paper
//               never counts on it);
//   intersects: the experiment's 95% CI overlaps the range. This is the criterion of the paper's
//               count, "good agreement ... in 12 of the 15 cases" (Sec. 6). Among the 11 samples
//               with a published experiment, its own Table 9 ranges miss ssms-pa66 and
//               msms-lpa66-sptfe on it, and its text says the 0.794 mm PTFE sample is
//               over-predicted (Sec. 5.1.4): that leaves 8 of 11, and 12 of 15 when the four
//               samples whose experiments appear only in figures all agree. On the inside
//               criterion PVC/PA66 misses as well ("does not align", Sec. 5.1.3): at most 11 of 15.
//               Its predictor's count (Sec. 6, "intersect the experimental data in all cases") is
//               this criterion too. study/core/paper_agreement.h works these counts out from the rows.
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
