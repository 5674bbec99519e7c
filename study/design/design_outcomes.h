#pragma once
// The outcomes a design study can constrain or optimise, one DEM run at a time: the paper's
// (particle-wall and particle-particle contact area per particle per second of residence, their
// ratio, the mean residence) and the run outcomes of study/job/run_outcomes.h (charge and charge
// to mass per parameter set, bulk and per species, the species contrast of a mixture, the
// steady throughput and hold-up). Named "<name>_<unit>" (unit omitted when it is 1), the names of
// a design file's constraints and objectives.
#include "model/dem_case.h"
#include "study/design/design_runs.h"

#include <atomic>
#include <string>
#include <vector>

namespace tribo::study {

// The outcome names of runs of case c, in the order evaluate_design_run gives their values.
std::vector<std::string> design_outcome_names(const model::DemCase& c);

// One DEM run of c (nothing written; near_field false: without Eq. 22's near field), its
// outcomes. A run cut short by a signal throws io::Interrupted (never a run's outcome).
RunOutcome evaluate_design_run(const model::DemCase& c, bool near_field, const std::atomic<bool>* stop);

}  // namespace tribo::study
