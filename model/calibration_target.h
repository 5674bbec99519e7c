#pragma once
// What the paper's own DEM gives for one case, the targets of `tribo fit` (the
// simulation_calibration.csv format, read by input/calibration_targets.h): the two ends of the
// simulated range of the bulk charge over the min/max parameter sets, and the ratio of
// particle-particle to particle-wall contact area with its 95% CI. The paper does not say which
// end belongs to which parameter set, so the ends are kept sorted and compared sorted. SI units.
#include <string>

namespace tribo::model {

struct CalibrationTarget {
    std::string case_id;
    double sim_range_low_C = 0.0;   // the lower end of the simulated bulk-charge range [C]
    double sim_range_high_C = 0.0;  // the higher end [C]
    double pp_over_pw = 0.0;        // PP/PW contact-area ratio [-]
    double pp_over_pw_ci95 = 0.0;   // half-width of its 95% CI [-], > 0
    std::string source;             // where in the paper, e.g. "Table 9"
};

}  // namespace tribo::model
