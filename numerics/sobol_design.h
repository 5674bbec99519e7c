#pragma once
// A quasi-random design of the unit cube: the Sobol' sequence (I. M. Sobol', USSR Comput. Math.
// Math. Phys. 7 (1967) 86-112) as GSL's gsl_qrng_sobol generates it (Antonov-Saleev, Bratley-Fox
// ACM TOMS 659), up to 40 dimensions. Deterministic: `skip` points of the sequence are passed
// over first (different skips give disjoint designs). Used for the points a response surface is
// fitted to (numerics/least_squares.h).
#include <vector>

namespace tribo::numerics {

inline constexpr int sobol_max_dimension = 40;  // GSL's table of primitive polynomials

// n points of [0, 1)^k; throws std::invalid_argument unless 1 <= k <= 40, n >= 0, skip >= 0.
std::vector<std::vector<double>> sobol_design(int k, int n, int skip = 0);

}  // namespace tribo::numerics
