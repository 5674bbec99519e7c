#pragma once
// Population balance with particle-particle exchanges (the paper's Sec. 2.2 reduced to events).
// Particles enter at their feed times, stay for a residence time drawn from their species'
// sample, meet the wall and particles of every species as Poisson processes with per-species
// rates (piecewise constant in bins of time since entry), and exchange charge with a partner
// picked among the particles inside at that moment, by the DEM's exact kernels
// (dem/charging/transfer.h; Eqs. 12-18, charge conserved in exchanges).
//
// Event driven, in two passes:
//  1. generate_population_events draws everything random (residence times, the event times by
//     inversion of the cumulative rate, dA by inverse transform of the DEM's distribution, partners
//     among the co-resident particles); none of it depends on the charging parameters.
//  2. replay_population moves charge for one parameter set. Wall relaxations compose exactly:
//     q* + (q - q*) e^(-kappa dA1/S) e^(-kappa dA2/S) = q* + (q - q*) e^(-kappa (dA1 + dA2)/S)
//     (Eq. 16 integrated), so a particle's wall events between two of its exchanges act as one
//     relaxation with their summed dA, applied when the particle is next needed.
// The three parameter sets replay the same events (common random numbers), so their
// differences carry no sampling noise. GSL's taus2 (L'Ecuyer's maximally equidistributed Tausworthe
// generator, period 2^88; 1.3x faster here than MT19937), seeded: bit-for-bit reproducible.
#include "model/charge_channel.h"
#include "reduced/distribution.h"

#include <cstdint>
#include <vector>

namespace tribo::reduced {

struct SpeciesStatistics {
    double radius_m = 0.0;
    std::vector<double> residence_s;         // the DEM's residence-time sample
    double bin_s = 0.02;                     // width of the rate bins (time since entry) [s]
    std::vector<double> wall_rate_per_s;     // wall events per second of residence, per bin (last bin holds beyond)
    EmpiricalDistribution wall_dA;           // dA per wall event [m^2]
    std::vector<std::vector<double>> pair_rate_per_s;  // [partner species][bin]: events a particle of this species has
    std::vector<EmpiricalDistribution> pair_dA;        // [partner species]: dA per event [m^2]
};

struct PopulationInput {
    std::vector<SpeciesStatistics> species;
    std::vector<int> feed_species;           // species of particle k, in feeding order
    std::vector<double> feed_time_s;         // entry time of particle k
    std::vector<double> initial_charge_C;    // optional per particle; empty: the channel's q0
};

struct PairEvent {
    double t_s;                              // absolute time
    std::uint32_t i, j;                      // initiator, partner (particle indices)
    double dA_m2;
};

struct PopulationEvents {
    std::vector<double> residence_s;         // per particle
    std::vector<std::size_t> wall_begin;     // particle k's wall events: [wall_begin[k], wall_begin[k+1])
    std::vector<double> wall_tau_s;          // time since entry, increasing per particle
    std::vector<double> wall_dA_m2;
    std::vector<PairEvent> pairs;            // in time order
    long unmatched_pair_events = 0;          // drawn while no partner of that species was inside (dropped)
    std::vector<std::vector<double>> partner_presence;  // [s][p]: fraction of s's residence with a p partner inside
};

// Throws std::invalid_argument for inconsistent inputs (lengths, species indices, bins, events
// with a rate but no dA distribution).
void check_population_input(const PopulationInput& in);

PopulationEvents generate_population_events(const PopulationInput& in, std::uint64_t seed);

struct PopulationOptions {
    bool walls_charge = true;                // false: wall events move no charge (checks of the exchanges)
    std::vector<double> record_tau_s;        // increasing times since entry at which to record each charge
};

struct PopulationResult {
    std::vector<double> exit_charge_C;       // per particle, in feeding order
    std::vector<double> residence_s;
    std::vector<std::vector<double>> charge_at_tau_C;  // [record point][particle]; NaN once it has left
    long wall_events = 0, pair_events = 0;
    double max_abs_charge_C = 0.0;
};

PopulationResult replay_population(const PopulationInput& in, const PopulationEvents& events,
                                   const model::ChargeChannel& channel, const PopulationOptions& options = {});

// Both passes for one parameter set.
PopulationResult run_population(const PopulationInput& in, const model::ChargeChannel& channel, std::uint64_t seed,
                                bool walls_charge = true);

}  // namespace tribo::reduced
