#pragma once
// The design outcomes of one finished DEM run, from its records alone (a pure function), and their
// aggregation over replicate runs. SI units throughout: charges [C], charge to mass [C/kg], times
// [s], throughput [1/s] and [kg/h] (the one non-SI unit, named in its column), hold-up [particles].
//
// Definitions (each over the particles that left through the bottom, with an exit charge):
//  - Charge per parameter set (channel): the bulk charge sum_i q_i (what a Faraday cup under the
//    outlet reads), the mean charge per particle and its spread, the sample standard deviation
//    over particles (n - 1 in the denominator); the same per species.
//  - Charge to mass q_i / m_i with m_i = (4/3) pi r^3 rho of the particle's species (its radius,
//    its material's density with the case's declared inputs in force): mean and SD over particles,
//    bulk and per species.
//  - Species contrast of a two-species mixture: the difference of the mean q/m, species 1 minus
//    species 2 in the case's order; and the overlap of the two q/m distributions,
//        overlap = 1 - D,   D = sup_x |F_1(x) - F_2(x)|,
//    with F_k the empirical distribution function of species k's q/m (D is the two-sample
//    Kolmogorov-Smirnov distance). Why this measure: a free-fall separator deflects a particle by
//    x = (q/m) E t^2 / 2 (without drag: separator/free_fall.h), so its landing is monotone in q/m
//    and a bin edge is a threshold on q/m. The best single threshold misclassifies the fraction
//    (1 - D) / 2 = overlap / 2 of each species on average (species weighted equally, so the
//    measure does not depend on the mixture's proportions): overlap = 1 for identical
//    distributions (a cut can do no better than chance, half misclassified), 0 for disjoint ones (a
//    cut separates them completely). It needs no bandwidth or distribution shape, and for two
//    Gaussians of equal SD sigma and means delta apart it equals their overlapping coefficient
//    2 Phi(-delta / (2 sigma)). Undefined (NaN) unless the case has exactly two species and both
//    left.
//  - Throughput in steady state: the exits sorted by time t_(0) <= ... <= t_(N-1); the first and
//    last k = floor(N / 10) exits are the transients (the charger filling while the first
//    particles pass, and emptying after the feed stops); throughput = (j - i) / (t_j - t_i) with
//    i = k, j = N - 1 - k (exits per second between the two), and the mass of exits i+1..j over
//    the same time in kg/h. Why 10%: each transient lasts about one spread of residence times and
//    holds about one hold-up of particles (Little's law: hold-up = rate x residence); at the
//    sweep's 46 particles/s and 0.14-0.24 s residence that is 6-11 particles of 150, under the 15
//    trimmed at each end. NaN with fewer than 3 exits.
//  - Hold-up in steady state: the mean of the hold-up samples (taken at equal intervals, so a time
//    average) between t_i and t_j; NaN without a sample there.
//  - Clogging: the run's flag (run::RunResult::clogged); an incomplete run (clogged, time limit,
//    interrupted) still has its outcomes over the particles that left, but aggregate_replicates
//    never averages it and counts it instead.
#include "dem/run/charger_run.h"
#include "model/dem_case.h"
#include "numerics/statistics.h"

#include <limits>
#include <string>
#include <vector>

namespace tribo::study {

struct DemJobResult;

// A run's records as the outcomes read them.
struct RunRecords {
    struct Particle {
        int species = -1;
        double t_exit_s = -1.0;             // < 0: did not leave through the bottom
        std::vector<double> exit_charge_C;  // per channel; NaN without one
    };
    std::vector<std::string> species;       // names, in the case's order
    std::vector<double> species_mass_kg;    // mass of one particle of each species
    std::vector<std::string> channels;      // parameter sets; empty without charging
    std::vector<Particle> particles;
    std::vector<run::HoldupSample> holdup;
    bool clogged = false;
    std::string incomplete;                 // run::incomplete_reason; "" for a complete run
};

// The records of a finished job of case `c` (the case it ran: its species, materials and declared inputs).
RunRecords records_of(const model::DemCase& c, const DemJobResult& r);
// The same from the result folder such a job wrote (particles.csv, holdup.csv, summary.csv), for a
// study that continues from runs done before; an InputError naming the file and cell for one
// missing or out of range (reduced/dem_files.h checks particles.csv).
RunRecords records_from_folder(const model::DemCase& c, const std::string& dir);

constexpr double no_value = std::numeric_limits<double>::quiet_NaN();

// Mean and sample SD over particles (NaN where undefined: SD needs two).
struct Spread {
    double mean = no_value, sd = no_value;
    int n = 0;
};
Spread spread_of(const std::vector<double>& x);

struct ChargeOutcome {
    std::string channel;
    double bulk_charge_C = 0.0;
    Spread charge_C, charge_to_mass_C_kg;                              // all species
    std::vector<Spread> species_charge_C, species_charge_to_mass_C_kg;  // per species
    double charge_to_mass_contrast_C_kg = no_value;                   // two species: mean(1) - mean(2)
    double charge_to_mass_overlap = no_value;                         // two species: 1 - D
};

struct SteadyWindow {
    double from_s = no_value, to_s = no_value;  // t_i and t_j above
    int exits = 0;                               // j - i
};

struct RunOutcomes {
    std::vector<std::string> species;
    std::vector<ChargeOutcome> charges;  // per channel
    SteadyWindow steady;
    double throughput_per_s = no_value, throughput_kg_h = no_value, holdup = no_value;
    int exited = 0;
    bool clogged = false;
    std::string incomplete;
    bool complete() const { return incomplete.empty(); }
};

RunOutcomes run_outcomes(const RunRecords& r);

// 1 - sup |F_a - F_b| of two samples' empirical distribution functions (see above); NaN if either is empty.
double distribution_overlap(std::vector<double> a, std::vector<double> b);
// The steady window of a set of exit times (any order).
SteadyWindow steady_window(std::vector<double> exit_times_s);

// One run's outcomes as named numbers, for tables: `name` in lower case with underscores
// (channel, then species as "ptfe_1_59", then the figure), `unit` as in column names (C, C_kg,
// per_s, kg_h, 1). The same names in the same order for every run of a case.
struct OutcomeValue {
    std::string name, unit;
    double value;
};
std::vector<OutcomeValue> outcome_values(const RunOutcomes& o);
// A channel or species name as part of an outcome's name: "PTFE-1.59" -> "ptfe_1_59".
std::string outcome_token(const std::string& name);

// Replicate runs of one design: every outcome's mean and 95% CI over the complete runs only; the
// clogged and other incomplete runs counted (clog_fraction = clogged / runs), never averaged.
struct ReplicateOutcomes {
    int runs = 0, complete = 0, clogged = 0;
    double clog_fraction = no_value;
    std::vector<std::string> names, units;
    std::vector<numerics::MeanCI> stats;  // per name, over the complete runs
    // The statistics of `name`; n = 0 and NaN if no complete run has it.
    numerics::MeanCI of(const std::string& name) const;
};
ReplicateOutcomes aggregate_replicates(const std::vector<RunOutcomes>& runs);

}  // namespace tribo::study
