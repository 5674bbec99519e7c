#include "reduced/monte_carlo.h"

#include "dem/charging/transfer.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace tribo::reduced {

MonteCarloResult wall_only_monte_carlo(const WallOnlyModel& m, const std::vector<double>& residence, int particles,
                                       const std::vector<double>& times, std::uint64_t seed) {
    if (m.dA_samples.empty() || m.rate_per_s.empty()) throw std::invalid_argument("monte carlo: empty statistics");
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), seed);
    MonteCarloResult r;
    r.times_s = times;
    r.charge_at.assign(times.size(), {});
    const double sigma_sat = m.q_sat / m.surface;
    for (int p = 0; p < particles; ++p) {
        const double stay = residence.empty() ? std::numeric_limits<double>::infinity()
                                              : residence[gsl_rng_uniform_int(rng.get(), residence.size())];
        double q = m.q0, t = 0.0;
        std::size_t obs = 0;
        for (;;) {
            // The next event of a piecewise-constant Poisson process: an exponential wait within
            // the current bin, or on to the bin's edge (memorylessness makes the restart exact).
            const std::size_t b = std::min(m.rate_per_s.size() - 1, static_cast<std::size_t>(t / m.bin_s));
            const double lambda = m.rate_per_s[b];
            const double edge = b + 1 < m.rate_per_s.size() ? (b + 1) * m.bin_s : std::numeric_limits<double>::infinity();
            const double wait = lambda > 0.0 ? gsl_ran_exponential(rng.get(), 1.0 / lambda) : std::numeric_limits<double>::infinity();
            const bool event = t + wait < edge;
            const double t_next = event ? t + wait : edge;
            // Observations before the next change see the present charge.
            const double until = std::min(t_next, stay);
            while (obs < times.size() && times[obs] < until) r.charge_at[obs++].push_back(q);
            if (t_next >= stay || std::isinf(t_next)) break;
            if (std::isinf(stay) && obs == times.size()) break;
            t = t_next;
            if (event) {
                const double dA = m.dA_samples[gsl_rng_uniform_int(rng.get(), m.dA_samples.size())];
                q += charging::wall_transfer(q, m.surface, sigma_sat, 0.0, m.kappa, dA);  // Eqs. 12, 13, 16
            }
        }
        while (obs < times.size() && times[obs] < stay) r.charge_at[obs++].push_back(q);
        r.exit_charge_C.push_back(q);
    }
    return r;
}

}  // namespace tribo::reduced
