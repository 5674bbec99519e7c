#pragma once
// Monte Carlo population balance in the wall-only limit: each particle's residence time is drawn
// from the DEM's sample, wall events arrive as a Poisson process with the DEM's rate per bin of
// time since entry, and each event's dA is drawn from the DEM's dA sample; an event moves charge
// by the same exact relaxation the DEM uses (dem/charging/transfer.h). GSL random numbers, seeded:
// the same seed gives the same numbers bit for bit.
#include "reduced/moments.h"

#include <cstdint>
#include <vector>

namespace tribo::reduced {

struct MonteCarloResult {
    std::vector<double> times_s;                    // the observation times
    std::vector<std::vector<double>> charge_at;     // [time][particle]: charge of particles still inside
    std::vector<double> exit_charge_C;              // per simulated particle
};

// residence_s: the DEM's residence-time sample (empty: every particle stays past the last time).
MonteCarloResult wall_only_monte_carlo(const WallOnlyModel& m, const std::vector<double>& residence_s, int particles,
                                       const std::vector<double>& times, std::uint64_t seed);

}  // namespace tribo::reduced
