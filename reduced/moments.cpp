#include "reduced/moments.h"

#include "numerics/cvode_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tribo::reduced {

void event_factor_moments(const WallOnlyModel& m, double& m1, double& m2) {
    if (m.dA_samples.empty()) throw std::invalid_argument("moments: no dA samples");
    m1 = m2 = 0.0;
    for (double dA : m.dA_samples) {
        const double f = std::exp(-m.kappa * dA / m.surface);
        m1 += f;
        m2 += f * f;
    }
    m1 /= m.dA_samples.size();
    m2 /= m.dA_samples.size();
}

std::vector<MomentPoint> wall_only_moments(const WallOnlyModel& m, const std::vector<double>& times) {
    if (m.rate_per_s.empty()) throw std::invalid_argument("moments: no rates");
    double m1, m2;
    event_factor_moments(m, m1, m2);
    auto rate = [&m](double t) {
        const std::size_t b = std::min(m.rate_per_s.size() - 1, static_cast<std::size_t>(std::max(0.0, t) / m.bin_s));
        return m.rate_per_s[b];
    };
    const double u0 = m.q0 - m.q_sat;
    const double scale = std::max(std::abs(u0), 1e-30);
    std::vector<MomentPoint> out;
    // The rate jumps at bin edges: integrate bin by bin, restarting CVODE at each edge.
    std::vector<double> y{u0 / scale, (u0 / scale) * (u0 / scale)};  // scaled E[u], E[u^2]
    double t = 0.0;
    double lambda = rate(0.0);
    numerics::CvodeSolver solver(
        2,
        [&](double, const double* yy, double* yd) {
            yd[0] = -lambda * (1.0 - m1) * yy[0];
            yd[1] = -lambda * (1.0 - m2) * yy[1];
        },
        [](double, const double*, double*) {}, {}, 1e-10, {1e-14, 1e-14});
    solver.start(0.0, y);
    for (double target : times) {
        if (target < t) throw std::invalid_argument("moments: times must ascend");
        while (t < target) {
            const double edge = (std::floor(t / m.bin_s + 1e-12) + 1.0) * m.bin_s;
            const double stop = std::min(target, edge);
            lambda = rate(t);
            solver.start(t, y);  // the rate is constant up to `stop`
            solver.advance_to(stop, y);
            t = stop;
        }
        const double mean_u = y[0] * scale, second = y[1] * scale * scale;
        out.push_back({target, m.q_sat + mean_u, second - mean_u * mean_u});
    }
    return out;
}

}  // namespace tribo::reduced
