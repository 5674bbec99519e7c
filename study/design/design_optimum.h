#pragma once
// The designs a study proposes from its surfaces: for each combination of the integer and choice
// variables' levels, the continuous variables that maximise the first objective's predicted mean
// (minimise, for a minimised one) under the constraints (numerics/surface/constrained_optimum.h):
// each constraint's predicted mean on its side of the bound, the predicted clog fraction at most
// max_clog_fraction when the study forbids clogging, the tube at least k particle diameters.
// The candidates are returned best first; the confirmation runs decide (design_study.h).
#include "model/dem_case.h"
#include "model/design_spec.h"
#include "study/design/design_analysis.h"

#include <map>
#include <string>
#include <vector>

namespace tribo::study {

// A design whose predicted clog fraction exceeds this is infeasible (besides the confirmation's
// rule: no replicate may clog).
inline constexpr double max_clog_fraction = 0.1;

struct Candidate {
    DesignPoint values;
    std::vector<double> unit;
    double predicted = 0.0, predicted_sd = 0.0;  // first objective, its unit
    double predicted_clog = 0.0;
};

// `surfaces` by outcome name (the objectives' and constraints' at least), `clog` the clog surface.
std::vector<Candidate> propose_designs(const model::DesignSpec& s, const model::DemCase& base,
                                       const std::map<std::string, OutcomeSurface>& surfaces, const OutcomeSurface& clog);

// The Pareto front of the two objectives' predicted means over `n` quasi-random feasible designs
// (Sobol points rounded to the variables' levels, the constraints as above): each front point
// with both predictions and their SDs.
struct FrontPoint {
    DesignPoint values;
    double first = 0.0, first_sd = 0.0, second = 0.0, second_sd = 0.0;
};
std::vector<FrontPoint> predicted_front(const model::DesignSpec& s, const model::DemCase& base,
                                        const std::map<std::string, OutcomeSurface>& surfaces, const OutcomeSurface& clog, int n);

}  // namespace tribo::study
