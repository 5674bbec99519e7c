#pragma once
// The step budget of a DEM run, checked before it starts: a run takes at most
// run.max_time_s / dt steps (it ends earlier when its particles are out, but a clogged or slow
// run goes on to the limit), and a bound far beyond what one core can step is a run that never
// ends in practice: a time step slipped by orders of magnitude (run.dt_s = 1e-300, a radius in
// the wrong unit that makes the default rule tiny). Refused unless the user insists (--force-dt).
#include <string>

namespace tribo::study {

// At most 1e9 steps. A shipped 300-particle sample steps at about 2.4 us a step on one core
// (cases/dem-results/samples/ssss-ptfe-1.59-baffle: 2.85e6 steps in 6.8 s of wall time), so a
// run that goes to its time limit at 1e9 steps takes 40 minutes at the least and days for a
// full charger; the shipped cases' bounds reach 1.3e8 at most (msms-lpa66-sptfe: 60 s at
// 4.6e-7 s; tests/unit/test_limits.cpp checks every one), a factor 7.6 below the limit.
constexpr double max_run_steps = 1e9;

// The largest number of steps of a run: max_time_s / dt_s (inf if dt_s is 0 or not finite).
double estimated_steps(double max_time_s, double dt_s);

struct StepBudgetInput {
    double max_time_s = 0.0;    // run.max_time_s of the case
    double dt_s = 0.0;          // the time step the run would use
    std::string case_path;      // the case file, for the message
    std::string dt_source;      // where dt came from: "--dt-s", "run.dt_s" or the default rule's text
    bool dt_given = false;      // dt_source names an option or key (else the default rule chose dt)
    bool force = false;         // --force-dt: run anyway
};

// Throws InputError when estimated_steps exceeds max_run_steps and force is false. It names
// the option or key that set dt (or run.max_time_s when the default rule chose dt), the value
// as given, the estimated steps, the limit, and the reason.
void check_step_budget(const StepBudgetInput& in);

}  // namespace tribo::study
