#pragma once
// Per-run figures of the paper's Section 3.3: contact area per particle per second of residence
// (particle-wall and particle-particle), their ratio, the residence time, the hold-up and the
// energy balance. Over the particles that left through the bottom.
#include "numerics/statistics.h"
#include "dem/run/charger_run.h"

#include <string>
#include <vector>

namespace tribo::records {

using numerics::MeanCI;

struct RunSummary {
    int particles = 0;            // that left through the bottom
    MeanCI pw_area_rate_m2_s;     // sum of particle-wall dA of a particle / its residence time
    MeanCI pp_area_rate_m2_s;
    double pw_over_pp = 0.0;      // ratio of the two means
    MeanCI residence_s;
    MeanCI pw_contacts_per_s, pp_contacts_per_s;
    double mean_holdup = 0.0;     // time average over the samples
    int max_holdup = 0;
    double energy_residual = 0.0; // (E_end + dissipated + outflow - inflow - E_start) / inflow
    bool clogged = false;
    std::string incomplete;  // run::incomplete_reason: "" for a complete run; else never averaged
    std::vector<std::string> failed_checks;  // physical checks of the run (see physical_checks); empty: passed
};

RunSummary summarize(const run::RunResult& r);

// Physical checks of a finished run, each a sentence naming the figure and its limit: particles
// that escaped through a wall (a time step too large for the stiffness, or a geometry fault), an
// energy residual far above round-off and time-step error, and an overlap beyond the energy bound
// of an isolated contact.
std::vector<std::string> physical_checks(const RunSummary& s, const run::RunResult& r);

// key,value lines with units in the keys.
std::string summary_csv(const RunSummary& s, const run::RunResult& r);
// Human-readable block for the terminal and reports.
std::string summary_text(const RunSummary& s, const run::RunResult& r);

// CSV of the per-particle records (columns documented in docs/formats.md).
// extra_columns[k] is filled from extra_values[k][particle index] (e.g. exit charges per channel).
std::string particles_csv(const run::RunResult& r, const std::vector<std::string>& species_names,
                          const std::vector<std::string>& extra_columns = {},
                          const std::vector<std::vector<double>>& extra_values = {});
std::string holdup_csv(const run::RunResult& r);

}  // namespace tribo::records
