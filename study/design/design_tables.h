#pragma once
// The tables of a design study (study/design/design_study.h), CSV with units in the column names
// and aligned text for people (charges in nC, charge to mass in uC/kg there).
#include "io/table.h"
#include "model/design_spec.h"
#include "study/design/design_analysis.h"
#include "study/design/design_optimum.h"
#include "study/design/design_runs.h"

#include <map>
#include <string>
#include <vector>

namespace tribo::study {

// Every run: role, point, replicate, seed, the variables, complete, incomplete, wall_s, outcomes.
io::CsvRows runs_csv(const model::DesignSpec& s, const std::vector<std::string>& outcomes, const std::vector<DesignRun>& runs);

// Per design point: the variables, runs, complete, clogged, and the mean of each outcome.
io::CsvRows points_csv(const model::DesignSpec& s, const std::vector<std::string>& outcomes, const std::vector<PointSummary>& p);

// Per surface: points, replicates, the replicate scatter (SD of one run, SE of a point's mean),
// the leave-one-out RMSE and its ratio to that SE.
io::Table surface_table(const std::vector<OutcomeSurface>& surfaces);

io::Table candidates_table(const model::DesignSpec& s, const std::vector<Candidate>& c);
io::CsvRows front_csv(const model::DesignSpec& s, const std::vector<FrontPoint>& front);

// A confirmed design beside the paper's: runs, clogged, each objective's mean and 95% CI, its
// surface's prediction, Welch's test on the difference from the paper's design.
struct Confirmation {
    std::string design;  // "chosen-1", ..., "paper"
    DesignPoint values;
    int runs = 0, complete = 0, clogged = 0;
    bool rejected = false;
    std::vector<std::vector<double>> objective_values;  // per objective, over the complete runs
    std::vector<double> predicted, predicted_sd;        // per objective, by its surface
    bool outside_ranges = false;                        // a variable outside the design's range (the paper's may be)
};
io::Table confirmation_table(const model::DesignSpec& s, const std::vector<Confirmation>& c);

// "unit" of an outcome column for people: nC for _C, uC/kg for _C_kg, as is otherwise; and the factor.
std::pair<std::string, double> display_unit(const std::string& outcome);

}  // namespace tribo::study
