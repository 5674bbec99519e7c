#pragma once
// Moment equations of the wall-only population balance, integrated by CVODE.
//
// Mathematics. Let u = q - q_sat. A wall event maps u to f u with f = exp(-kappa dA / S), dA drawn
// from the DEM's distribution for that kind of event; events arrive at rate lambda(tau) (tau: time
// since entry, piecewise constant in bins). With m1 = E[f] and m2 = E[f^2] over dA:
//   d E[u]   / dtau = -lambda(tau) (1 - m1) E[u]
//   d E[u^2] / dtau = -lambda(tau) (1 - m2) E[u^2]
// exact for a Poisson process (each event acts independently of the past). Then
// mean = q_sat + E[u] and variance = E[u^2] - E[u]^2.
#include <vector>

namespace tribo::reduced {

struct WallOnlyModel {
    double q0 = 0.0, q_sat = 0.0;          // initial and saturation charge [C]
    double kappa = 0.0, surface = 0.0;     // kappa_c,PW and 4 pi r^2 [m^2]
    std::vector<double> dA_samples;        // dA per wall event [m^2] (the DEM's distribution)
    double bin_s = 0.02;                   // width of the rate bins [s]
    std::vector<double> rate_per_s;        // lambda per bin of time since entry; the last holds beyond
};

struct MomentPoint {
    double t_s, mean_C, variance_C2;
};

// Mean and variance at the requested times (ascending), from CVODE with rtol 1e-10.
std::vector<MomentPoint> wall_only_moments(const WallOnlyModel& m, const std::vector<double>& times);

// m1 = E[exp(-kappa dA/S)] and m2 = E[exp(-2 kappa dA/S)] over the samples.
void event_factor_moments(const WallOnlyModel& m, double& m1, double& m2);

}  // namespace tribo::reduced
