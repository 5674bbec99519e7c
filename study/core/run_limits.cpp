#include "study/core/run_limits.h"

#include "model/input_error.h"

#include <fmt/format.h>

#include <cmath>

namespace tribo::study {

double estimated_steps(double max_time_s, double dt_s) {
    if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return INFINITY;
    return max_time_s / dt_s;
}

void check_step_budget(const StepBudgetInput& in) {
    const double steps = estimated_steps(in.max_time_s, in.dt_s);
    if (in.force || steps <= max_run_steps) return;
    const std::string why = fmt::format(
        "the run may take up to run.max_time_s / dt = {} s / {} s = {:.3g} steps, more than the limit of {:.0e} "
        "steps (at 2.4 us a step for a 300-particle sample, 40 minutes at the least and days for a full charger): a "
        "time step or time limit off by orders of magnitude",
        in.max_time_s, in.dt_s, steps, max_run_steps);
    if (in.dt_given) {
        const std::string source = in.dt_source == "--dt-s" ? "command line" : in.case_path;
        throw InputError(source, in.dt_source, fmt::format("{}", in.dt_s),
                         why + "; give a larger time step, a smaller run.max_time_s, or pass --force-dt");
    }
    throw InputError(in.case_path, "run.max_time_s", fmt::format("{}", in.max_time_s),
                     why + fmt::format(" (dt = {} s is the default rule's: {}); check the radii and materials (a unit "
                                       "slip?), give a smaller run.max_time_s, or pass --force-dt",
                                       in.dt_s, in.dt_source));
}

}  // namespace tribo::study
