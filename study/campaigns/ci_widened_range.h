#pragma once
// The honest interval: the range of the bulk charge compared with the
// experiments widened by the uncertainty of the calibrated unpublished inputs. Per sample the
// DEM runs at the calibrated values and, one input at a time, at each end of that input's 95% CI
// (the others at their calibrated values): 1 + 2k runs. The honest range runs from the lowest to
// the highest bulk charge of the min and max parameter sets over all of them. One-at-a-time ends
// bound a monotone response; a response with an interior extremum or a strong interaction is
// covered only approximately (stated in the report).
#include "input/unpublished.h"
#include "io/table.h"
#include "study/campaigns/dem_all.h"

#include <atomic>
#include <string>
#include <vector>

namespace tribo::study {

struct CiWidenedRange {
    std::string id, condition;
    double narrow_low_C = 0.0, narrow_high_C = 0.0;  // min/max sets at the calibrated values
    double widened_low_C = 0.0, widened_high_C = 0.0;  // over the CI ends too
    int runs = 0;
    bool has_experiment = false;
    double experiment_C = 0.0, ci95_C = 0.0;
};

// `samples` are the runs at the calibrated values (run_all_samples with the overlay).
std::vector<CiWidenedRange> ci_widened_ranges(const std::vector<SampleResult>& samples, const input::InputOverlay& overlay, int jobs,
                                       bool quiet, const std::atomic<bool>* stop);

// The paper's narrow criterion and the honest one side by side.
io::Table ci_widened_table(const std::vector<CiWidenedRange>& r);

}  // namespace tribo::study
