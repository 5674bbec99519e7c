#pragma once
// Bulk charge versus feed rate (beyond the paper; its Sec. 5 attributes the low charge of 0.794 mm
// PTFE to a feed of 107 particles/s instead of about 46). From DEM runs of one sample at several
// feed rates, the event rates and the residence time are expressed as linear functions of the
// hold-up H (the mean number of particles inside in steady feeding), fitted by least squares
// (GSL). At a feed rate F the hold-up solves Little's law H = F tau(H); the population balance
// then runs with the base run's per-bin rate profiles scaled to the fitted rates at H, its
// residence sample (and bins) stretched to tau(H), and particles entering every 1/F seconds.
#include "model/dem_case.h"
#include "reduced/population.h"

#include <string>
#include <vector>

namespace tribo::reduced {

struct FeedRun {
    std::string dir;
    double feed_rate_per_s = 0.0;
    double holdup = 0.0;                          // steady-feeding mean number inside
    PopulationInput input;
    std::vector<double> residence_mean_s;         // per species
    std::vector<double> wall_rate_per_s;          // per species, all times since entry
    std::vector<std::vector<double>> pair_rate_per_s;  // [species][partner species]
    std::vector<std::string> channels;            // q_exit_<channel>_C columns of particles.csv
    std::vector<double> dem_bulk_C;               // the DEM's bulk exit charge per channel
};

// Reads a `tribo dem` result folder (particles.csv, contact_stats.csv, dA_distribution.csv and the
// resolved case.toml for the feed rate). Steady hold-up: the time average of the number inside
// between the first exit and the last insertion (the whole run if that window is empty).
FeedRun read_feed_run(const std::string& dir, const model::DemCase& c);

struct LinearFit {
    double c0 = 0.0, c1 = 0.0;                    // y = c0 + c1 H
    double se0 = 0.0, se1 = 0.0;                  // standard errors (from the residual scatter; 0 with two runs)
    double at(double H) const { return c0 + c1 * H; }
};

struct FeedModel {
    std::vector<LinearFit> residence_s, wall_rate;           // per species
    std::vector<std::vector<LinearFit>> pair_rate;           // [species][partner]
    std::vector<double> species_fraction;                    // count fraction per species
};

// At least two runs with different hold-ups.
FeedModel fit_feed_model(const std::vector<FeedRun>& runs);

// Solves H = F sum_s x_s tau_s(H). NaN when there is no steady state (the residence grows with
// hold-up as fast as the feed fills the charger: the charger clogs).
double holdup_at_feed(const FeedModel& m, double feed_rate_per_s);

// The population input at feed rate F, built on `base` (the run whose hold-up is nearest).
PopulationInput input_at_feed(const FeedModel& m, const FeedRun& base, double feed_rate_per_s);

}  // namespace tribo::reduced
