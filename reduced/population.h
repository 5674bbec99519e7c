#pragma once
// Population balance with particle-particle exchanges: particles enter at their feed times, stay
// for a residence time drawn from their species' sample, meet the wall and particles of every
// species as Poisson processes with per-species rates (functions of time since entry, in bins),
// and exchange charge with a partner picked among the particles inside at that moment, by the
// DEM's exact kernels (dem/charging/transfer.h; Eqs. 12-18, charge conserved in exchanges).
// Time advances in fixed steps; each step draws Poisson event counts (GSL, seeded).
#include "dem/charging/charge_tracker.h"

#include <cstdint>
#include <vector>

namespace tribo::reduced {

struct SpeciesStatistics {
    double radius_m = 0.0;
    std::vector<double> residence_s;         // the DEM's residence-time sample
    double bin_s = 0.02;
    std::vector<double> wall_rate_per_s;     // wall events per second of residence, per bin
    std::vector<double> wall_dA;             // dA per wall event [m^2]
    std::vector<std::vector<double>> pair_rate_per_s;  // [partner species][bin]: events a particle of this species has
    std::vector<std::vector<double>> pair_dA;          // [partner species]: dA per event
};

struct PopulationInput {
    std::vector<SpeciesStatistics> species;
    std::vector<int> feed_species;           // species of particle k, in feeding order
    std::vector<double> feed_time_s;         // entry time of particle k
    double dt_s = 1e-4;                      // step of the population clock
    std::vector<double> initial_charge_C;    // optional per particle; empty: the channel's q0
};

struct PopulationResult {
    std::vector<double> exit_charge_C;       // per particle, in feeding order
    std::vector<double> residence_s;
    long wall_events = 0, pair_events = 0;
    double max_abs_charge_C = 0.0;
};

// One parameter channel (charging::ChargeChannel, the DEM's tables). walls_charge = false: wall
// events move no charge (for checks of the exchanges).
PopulationResult run_population(const PopulationInput& in, const charging::ChargeChannel& channel, std::uint64_t seed,
                                bool walls_charge = true);

}  // namespace tribo::reduced
