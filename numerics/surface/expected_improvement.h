#pragma once
// Expected improvement of a Gaussian prediction over the best value so far, for maximisation
// (Jones, Schonlau & Welch, J. Global Optim. 13 (1998) 455-492, Eq. 15, written for a maximum):
//   EI = (mu - best) Phi(z) + s phi(z),  z = (mu - best) / s,  s = sqrt(variance),
// the mean of max(Y - best, 0) for Y ~ N(mu, s^2); Phi, phi the standard normal CDF and density.
// With zero variance EI = max(mu - best, 0). For a minimised objective pass -mu and -best.
namespace tribo::numerics {

// Throws std::invalid_argument for a negative or non-finite variance or a non-finite mean or best.
double expected_improvement(double mean, double variance, double best);

}  // namespace tribo::numerics
