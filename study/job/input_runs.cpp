#include "study/job/input_runs.h"

#include "input/dem_case.h"
#include "input/unpublished.h"
#include "io/interrupt.h"
#include "model/input_error.h"
#include "numerics/statistics.h"
#include "study/job/dem_job.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tribo::study {

model::DemCase case_at(const std::string& path, const std::map<std::string, double>& values, const std::string& source) {
    model::DemCase c = input::load_dem_case(path);
    if (c.unpublished_path.empty())
        throw InputError(path, "case.unpublished", "", "this case declares no unpublished inputs to set");
    const model::DeclaredInputs decl = input::load_declared_inputs(c.unpublished_path);
    for (const auto& [name, value] : values) {
        const model::DeclaredInput* d = input::find_input(decl, name);
        // A design point at the end of a log range may round a few ulps past it.
        const double v = d && !d->categorical() ? std::clamp(value, d->low, d->high) : value;
        input::set_input(c, decl, name, v, source);
    }
    input::validate(c, input::case_library(c));
    return c;
}

std::vector<numerics::InputRange> numeric_ranges(const model::DeclaredInputs& decl, const std::vector<std::string>& names,
                                                 const std::string& source) {
    std::vector<numerics::InputRange> out;
    for (const std::string& name : names) {
        const model::DeclaredInput* d = input::find_input(decl, name);
        if (!d) throw InputError(source, "inputs", name, "not a declared input of " + decl.path);
        if (d->categorical()) throw InputError(source, "inputs", name, "a reading (choices), not a numerical range");
        out.push_back({d->name, d->low, d->high, d->log_scale});
    }
    return out;
}

const std::vector<std::string>& figure_names() {
    static const std::vector<std::string> names{"pw_area_rate_m2_s", "pp_area_rate_m2_s", "pp_over_pw",
                                                "residence_s",       "holdup_particles",  "bulk_min_C",
                                                "bulk_avg_C",        "bulk_max_C"};
    return names;
}

std::vector<double> figure_values(const RunFigures& f) {
    return {f.pw_area_rate, f.pp_area_rate, f.pp_over_pw, f.residence_s, f.holdup, f.bulk_min_C, f.bulk_avg_C, f.bulk_max_C};
}

DemJobResult run_unwritten(const model::DemCase& c, const std::atomic<bool>* stop, bool near_field) {
    DemJobOptions o;
    o.quiet = true;
    o.stop = stop;
    model::DemCase run = c;
    if (!near_field) run.charging.near_field = false;
    DemJobResult r = run_dem_job(run, o);
    // A run cut short by a signal has figures of part of the sample: never returned (and so
    // never cached) as a run's.
    if (r.run.interrupted) throw io::Interrupted("interrupted: a run was cut short");
    return r;
}

RunFigures run_figures(const model::DemCase& c, const std::atomic<bool>* stop, bool near_field) {
    const DemJobResult r = run_unwritten(c, stop, near_field);
    RunFigures f;
    const auto& s = r.summary;
    f.pw_area_rate = s.pw_area_rate_m2_s.mean;
    f.pp_area_rate = s.pp_area_rate_m2_s.mean;
    f.pp_over_pw = f.pp_area_rate / f.pw_area_rate;
    // Delta method for a ratio of two means: (se_R / R)^2 = (se_pp / pp)^2 + (se_pw / pw)^2, with
    // se = CI half-width / 1.96 (the summary's 95% intervals); the two rates are taken independent.
    const double rel_pp = s.pp_area_rate_m2_s.half_width / 1.96 / f.pp_area_rate;
    const double rel_pw = s.pw_area_rate_m2_s.half_width / 1.96 / f.pw_area_rate;
    f.pp_over_pw_se = f.pp_over_pw * std::hypot(rel_pp, rel_pw);
    f.residence_s = s.residence_s.mean;
    f.holdup = s.mean_holdup;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    f.bulk_min_C = f.bulk_avg_C = f.bulk_max_C = nan;
    for (const ChargeResult& q : r.charges) {
        std::vector<double> left;
        for (double v : q.exit_C)
            if (std::isfinite(v)) left.push_back(v);
        const double se = left.size() > 1 ? std::sqrt(static_cast<double>(left.size())) * numerics::mean_ci95(left).stddev : nan;
        if (q.channel == "min") f.bulk_min_C = q.bulk_exit_C, f.bulk_min_se_C = se;
        if (q.channel == "avg") f.bulk_avg_C = q.bulk_exit_C, f.bulk_avg_se_C = se;
        if (q.channel == "max") f.bulk_max_C = q.bulk_exit_C, f.bulk_max_se_C = se;
    }
    f.wall_s = r.run.wall_seconds;
    f.checks_passed = s.failed_checks.empty();
    f.incomplete = s.incomplete;
    return f;
}

}  // namespace tribo::study
