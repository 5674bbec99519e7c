#pragma once
// Charge versus residence time when a particle meets only the grounded wall, as a Poisson
// process of rate lambda, each contact relaxing q towards q_sat by the factor
// f = exp(-kappa dA / S) (Eqs. 12-13, 16, integrated exactly: dem/charging/transfer.h).
// With k = 1 - f for a fixed dA, in closed form:
//   mean(t)     = q_sat (1 - e^(-k lambda t)) + q0 e^(-k lambda t)
//   variance(t) = (q_sat - q0)^2 [e^(-k lambda t (2 - k)) - e^(-2 k lambda t)]
#include <cmath>

namespace tribo::reduced {

inline double wall_only_mean(double q0, double q_sat, double k, double lambda, double t) {
    const double decay = std::exp(-k * lambda * t);
    return q_sat * (1.0 - decay) + q0 * decay;
}

inline double wall_only_variance(double q0, double q_sat, double k, double lambda, double t) {
    const double d = q_sat - q0;
    return d * d * (std::exp(-k * lambda * t * (2.0 - k)) - std::exp(-2.0 * k * lambda * t));
}

}  // namespace tribo::reduced
