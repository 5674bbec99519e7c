#pragma once
// DEM runs of a case at given values of the declared unpublished inputs (cases/unpublished.toml):
// the evaluations behind `tribo sensitivity` and `tribo fit`. Each run uses the case's own seed,
// so a point's figures are a pure function of the case and the values (and can be cached).
#include "model/dem_case.h"
#include "numerics/input_range.h"

#include <atomic>
#include <map>
#include <string>
#include <vector>

namespace tribo::study {

// The case file at `path` with `values` (declared input name -> SI value, a reading by its index)
// in force; every other declared input keeps its default. Unknown names and values outside their
// ranges are InputErrors naming `source`.
model::DemCase case_at(const std::string& path, const std::map<std::string, double>& values, const std::string& source);

// The declared inputs of a case as numerical ranges (readings excluded: they have no scale).
std::vector<numerics::InputRange> numeric_ranges(const model::DeclaredInputs& decl, const std::vector<std::string>& names,
                                                 const std::string& source);

// What a run gives the studies. Area rates per particle and second of residence [m^2/s]; the
// bulk charge at the exit per parameter set [C]; NaN where a run has no value (no charging).
struct RunFigures {
    double pw_area_rate = 0.0, pp_area_rate = 0.0, pp_over_pw = 0.0;
    double pp_over_pw_se = 0.0;  // standard error from the two rates' CIs (delta method)
    double residence_s = 0.0, holdup = 0.0;
    double bulk_min_C = 0.0, bulk_avg_C = 0.0, bulk_max_C = 0.0;
    // Standard error of a bulk charge from run to run, sqrt(N) sd(q_i) over the N particles that
    // left (their exit charges taken independent), per set.
    double bulk_min_se_C = 0.0, bulk_avg_se_C = 0.0, bulk_max_se_C = 0.0;
    double wall_s = 0.0;
    bool checks_passed = true;
    std::string incomplete;  // run::incomplete_reason: "" for a complete run; else the studies leave it out
};
// The names of RunFigures' quantities in order, with their units (for CSV columns).
const std::vector<std::string>& figure_names();
std::vector<double> figure_values(const RunFigures& f);

// One DEM run of `c`, nothing written. near_field = false runs it without the near field of
// Eq. 22 (E_contact is then the self field, Eq. 21): at a hold-up of 30 the near field costs 13x
// the run's time and moved ssms-ptfe's bulk charges by 0.3% (docs/performance.md), so the
// studies may leave it out when they say so; their results state it.
RunFigures run_figures(const model::DemCase& c, const std::atomic<bool>* stop, bool near_field = true);

// The DEM job behind run_figures, nothing written; a run cut short by a signal throws
// io::Interrupted (its figures would be of part of the sample).
struct DemJobResult;
DemJobResult run_unwritten(const model::DemCase& c, const std::atomic<bool>* stop, bool near_field);

}  // namespace tribo::study
