#pragma once
// An empirical distribution kept as its quantile function at evenly spaced levels 0, 1/m, ..., 1
// (linear interpolation between them, GSL's quantile definition). This is how the DEM's dA per
// event travels to the reduced model (dA_distribution.csv): a draw is the quantile at a uniform
// level, i.e. inverse-transform sampling of the interpolated empirical CDF.
#include <vector>

namespace tribo::reduced {

class EmpiricalDistribution {
public:
    EmpiricalDistribution() = default;
    // Quantiles at levels k / (m - 1), k = 0..m-1, non-decreasing; m = 1 is a point mass.
    static EmpiricalDistribution from_quantiles(std::vector<double> quantiles);
    // From raw samples, kept at `levels` evenly spaced quantile levels (GSL quantiles of the sorted sample).
    static EmpiricalDistribution from_samples(std::vector<double> samples, int levels = 101);

    bool empty() const { return q_.empty(); }
    // The value at level u in [0, 1].
    double quantile(double u) const;
    double mean() const;  // mean of the interpolated distribution (trapezoid over levels; exact for it)
    const std::vector<double>& quantiles() const { return q_; }

private:
    std::vector<double> q_;
};

}  // namespace tribo::reduced
