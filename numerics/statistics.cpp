#include "numerics/statistics.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <limits>

namespace tribo::numerics {

MeanCI mean_ci95(const std::vector<double>& x) {
    MeanCI r;
    r.n = static_cast<int>(x.size());
    if (x.empty()) {
        r.mean = r.half_width = r.stddev = std::numeric_limits<double>::quiet_NaN();
        return r;
    }
    r.mean = gsl_stats_mean(x.data(), 1, x.size());
    if (x.size() < 2) {
        r.half_width = r.stddev = std::numeric_limits<double>::quiet_NaN();
        return r;
    }
    r.stddev = gsl_stats_sd_m(x.data(), 1, x.size(), r.mean);
    r.half_width = gsl_cdf_tdist_Pinv(0.975, static_cast<double>(x.size() - 1)) * r.stddev / std::sqrt(double(x.size()));
    return r;
}

WelchTest welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
    WelchTest w;
    if (a.size() < 2 || b.size() < 2) {
        w.t = w.dof = w.p_value = std::numeric_limits<double>::quiet_NaN();
        return w;
    }
    const double ma = gsl_stats_mean(a.data(), 1, a.size()), mb = gsl_stats_mean(b.data(), 1, b.size());
    const double va = gsl_stats_variance_m(a.data(), 1, a.size(), ma) / a.size();
    const double vb = gsl_stats_variance_m(b.data(), 1, b.size(), mb) / b.size();
    const double se2 = va + vb;
    if (se2 == 0.0) {
        w.t = ma == mb ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), ma - mb);
        w.dof = static_cast<double>(a.size() + b.size() - 2);
        w.p_value = ma == mb ? 1.0 : 0.0;
        return w;
    }
    w.t = (ma - mb) / std::sqrt(se2);
    w.dof = se2 * se2 / (va * va / (a.size() - 1) + vb * vb / (b.size() - 1));  // Welch-Satterthwaite
    w.p_value = 2.0 * gsl_cdf_tdist_Q(std::abs(w.t), w.dof);
    return w;
}

}  // namespace tribo::numerics
