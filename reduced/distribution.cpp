#include "reduced/distribution.h"

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <stdexcept>

namespace tribo::reduced {

EmpiricalDistribution EmpiricalDistribution::from_quantiles(std::vector<double> quantiles) {
    if (!std::is_sorted(quantiles.begin(), quantiles.end()))
        throw std::invalid_argument("empirical distribution: quantiles must not decrease");
    EmpiricalDistribution d;
    d.q_ = std::move(quantiles);
    return d;
}

EmpiricalDistribution EmpiricalDistribution::from_samples(std::vector<double> samples, int levels) {
    if (samples.empty()) return {};
    if (levels < 2) throw std::invalid_argument("empirical distribution: at least two levels");
    gsl_sort(samples.data(), 1, samples.size());
    std::vector<double> q(static_cast<std::size_t>(levels));
    for (int k = 0; k < levels; ++k)
        q[k] = gsl_stats_quantile_from_sorted_data(samples.data(), 1, samples.size(), double(k) / (levels - 1));
    return from_quantiles(std::move(q));
}

double EmpiricalDistribution::quantile(double u) const {
    if (q_.size() == 1) return q_[0];
    const double x = std::clamp(u, 0.0, 1.0) * double(q_.size() - 1);
    const std::size_t k = std::min(q_.size() - 2, static_cast<std::size_t>(x));
    const double f = x - double(k);
    return q_[k] + f * (q_[k + 1] - q_[k]);
}

double EmpiricalDistribution::mean() const {
    if (q_.size() == 1) return q_[0];
    double s = 0.0;
    for (std::size_t k = 0; k + 1 < q_.size(); ++k) s += 0.5 * (q_[k] + q_[k + 1]);
    return s / double(q_.size() - 1);
}

}  // namespace tribo::reduced
