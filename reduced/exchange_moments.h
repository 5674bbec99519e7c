#pragma once
// Moment equations of the population balance with particle-particle exchanges (mean field),
// integrated by CVODE: the mean and variance of charge versus time since entry, per species.
//
// Mathematics. For a particle of species s at age tau with charge q:
//   wall event (rate lambda_w,s(tau)): q -> f q + (1 - f) q_sat,  f = exp(-kappa_PW dA / S_s)   (Eq. 16)
//   exchange with species p (rate r_sp(tau)), partner charge q' drawn from the co-resident p:
//     q -> (1 - a) q + b q' + c,  with g = exp(-kappa dA (1/S_s + 1/S_p)), inv = 1/S_s + 1/S_p,
//     a = (1-g)/(inv S_s), b = (1-g)/(inv S_p), c = (1-g) eps0 Gamma_sp / inv            (Eqs. 14, 17, 18)
// so for the moments m = E[q], M = E[q^2] (Q, Q2: the partner population's moments):
//   dm/dtau = lambda_w (1 - E f)(q_sat - m) + sum_p r_sp (-E[a] m + E[b] Q_p + E[c])
//   dM/dtau = lambda_w (E[f^2] M + 2 E[f(1-f)] q_sat m + E[(1-f)^2] q_sat^2 - M)
//           + sum_p r_sp (E[(1-a)^2] M + E[b^2] Q2_p + E[c^2] + 2 E[(1-a)b] m Q_p + 2 E[(1-a)c] m + 2 E[bc] Q_p - M)
// with expectations over the DEM's dA distribution of that kind of event. The rates mirror the
// Monte Carlo (population.h): species s starts events with p > s at lambda_sp(tau) and receives
// those of p < s at H_p <lambda_ps> / H_s (H: hold-up, <.>: average over the co-resident ages);
// for p = s a particle starts at lambda_ss(tau)/2 and receives at <lambda_ss>/2. The partner
// moments are the survival-weighted averages over age of m_p and M_p (steady feeding), found by
// fixed-point iteration. The mean field treats the partner's charge as independent of the
// particle's own, which is exact in the wall-only limit (then wall_only_moments agrees).
#include "reduced/population.h"

#include <vector>

namespace tribo::reduced {

struct MomentCurve {
    std::vector<double> tau_s, mean_C, variance_C2;
};

struct ExchangeMoments {
    std::vector<MomentCurve> species;
    std::vector<double> exit_mean_C, exit_variance_C2;  // over the residence-time sample, per species
    double bulk_C = 0.0;                                // sum over the particles of the input
    int iterations = 0;                                 // of the partner-moment fixed point
};

ExchangeMoments exchange_moments(const PopulationInput& in, const model::ChargeChannel& channel, int grid_points = 201);

}  // namespace tribo::reduced
