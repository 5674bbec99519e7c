#pragma once
// Sample statistics for run summaries and design comparisons (GSL: t distribution).
#include <vector>

namespace tribo::numerics {

struct MeanCI {
    double mean = 0.0;
    double half_width = 0.0;  // of the two-sided 95% confidence interval of the mean (Student t)
    double stddev = 0.0;      // sample standard deviation
    int n = 0;
};

// Mean with the 95% CI half-width t_{0.975, n-1} s / sqrt(n); half_width is NaN for n < 2.
MeanCI mean_ci95(const std::vector<double>& x);

struct WelchTest {
    double t = 0.0;        // (mean_a - mean_b) / sqrt(s_a^2/n_a + s_b^2/n_b)
    double dof = 0.0;      // Welch-Satterthwaite degrees of freedom
    double p_value = 1.0;  // two-sided
};
WelchTest welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace tribo::numerics
