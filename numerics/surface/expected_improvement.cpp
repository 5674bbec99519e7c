#include "numerics/surface/expected_improvement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tribo::numerics {

double expected_improvement(double mean, double variance, double best) {
    if (!(std::isfinite(mean) && std::isfinite(best) && std::isfinite(variance) && variance >= 0.0))
        throw std::invalid_argument("expected_improvement: the mean and best must be finite and the variance finite and >= 0");
    const double gain = mean - best;
    if (variance == 0.0) return std::max(gain, 0.0);
    const double s = std::sqrt(variance);
    const double z = gain / s;
    const double cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));                  // Phi(z)
    const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);         // phi(z)
    // Jones et al. (1998) Eq. 15; the two terms nearly cancel far below best (z << 0), where
    // rounding could leave a tiny negative value.
    return std::max(0.0, gain * cdf + s * pdf);
}

}  // namespace tribo::numerics
