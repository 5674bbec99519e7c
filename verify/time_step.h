#pragma once
// The default DEM time step of a charger model: 0.2 Rayleigh time of the smallest, softest species
// and the largest dt keeping the contact area of every pair within 1% of the CVODE oracle's
// (convergence.h). It lives here, beside its oracle, and the DEM receives the dt it gives.
#include "dem/run/charger_setup.h"

#include <string>

namespace tribo::verify {

struct TimeStepChoice {
    double dt_s = 0.0;
    double rayleigh_limit_s = 0.0;  // 0.2 T_Rayleigh of the smallest, softest species
    double contact_limit_s = 0.0;   // largest dt keeping dA within 1% for every pair (convergence.h)
    std::string binding;            // which limit binds, and for which pair
};
// The default: the smaller of the two limits, rounded down to 4 significant digits. The contact
// limit uses the DEM's contact options. The limits come from CVODE (contact time and dA of the
// oracle), and a DEM run depends on every bit of its dt: rounding keeps a change in the oracle's
// last bits (a better-conditioned CVODE state, another SUNDIALS) out of the DEM's records, and
// rounding down keeps the rule a bound (at most 0.1% below it).
// x rounded towards zero to `digits` significant decimal digits (x > 0 and finite; else x).
double round_down_significant(double x, int digits);
TimeStepChoice default_time_step(const run::ChargerModel& m, double impact_speed_bound, const contact::ContactOptions& options,
                                 contact::DashpotVelocity dashpot_velocity);

}  // namespace tribo::verify
