#include "reduced/population.h"

#include "dem/charging/transfer.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace tribo::reduced {

namespace {
double rate_at(const std::vector<double>& rates, double bin_s, double tau) {
    if (rates.empty()) return 0.0;
    return rates[std::min(rates.size() - 1, static_cast<std::size_t>(std::max(0.0, tau) / bin_s))];
}
}  // namespace

PopulationResult run_population(const PopulationInput& in, const charging::ChargeChannel& ch, std::uint64_t seed,
                                bool walls_charge) {
    const std::size_t ns = in.species.size(), n = in.feed_species.size();
    if (in.feed_time_s.size() != n || ch.species.size() != ns || ch.pairs.size() != ns * ns)
        throw std::invalid_argument("population: inputs do not match");
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), seed);

    PopulationResult r;
    r.exit_charge_C.assign(n, 0.0);
    r.residence_s.assign(n, 0.0);
    std::vector<double> q(n, 0.0), leave(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
        const SpeciesStatistics& s = in.species[in.feed_species[k]];
        if (s.residence_s.empty()) throw std::invalid_argument("population: a species without residence times");
        r.residence_s[k] = s.residence_s[gsl_rng_uniform_int(rng.get(), s.residence_s.size())];
        leave[k] = in.feed_time_s[k] + r.residence_s[k];
        q[k] = in.initial_charge_C.empty() ? ch.species[in.feed_species[k]].initial_charge : in.initial_charge_C.at(k);
    }
    std::vector<std::vector<std::size_t>> inside(ns);  // particles inside, per species
    std::size_t next = 0;
    const double t_end = *std::max_element(leave.begin(), leave.end());
    for (double t = 0.0; t <= t_end + in.dt_s; t += in.dt_s) {
        while (next < n && in.feed_time_s[next] <= t) inside[in.feed_species[next]].push_back(next), ++next;
        for (std::size_t s = 0; s < ns; ++s) {
            auto& list = inside[s];
            for (std::size_t idx = 0; idx < list.size();) {
                const std::size_t k = list[idx];
                if (leave[k] <= t) {
                    r.exit_charge_C[k] = q[k];
                    list[idx] = list.back();
                    list.pop_back();
                    continue;
                }
                ++idx;
            }
        }
        for (std::size_t s = 0; s < ns; ++s) {
            const SpeciesStatistics& st = in.species[s];
            const double Si = charging::sphere_surface(st.radius_m);
            for (std::size_t idx = 0; idx < inside[s].size(); ++idx) {
                const std::size_t k = inside[s][idx];
                const double tau = t - in.feed_time_s[k];
                // Wall events: the exact relaxation of Eqs. 12, 13, 16.
                const unsigned nw = gsl_ran_poisson(rng.get(), rate_at(st.wall_rate_per_s, st.bin_s, tau) * in.dt_s);
                for (unsigned e = 0; e < nw && !st.wall_dA.empty(); ++e) {
                    ++r.wall_events;
                    if (!walls_charge) continue;
                    const double dA = st.wall_dA[gsl_rng_uniform_int(rng.get(), st.wall_dA.size())];
                    q[k] += charging::wall_transfer(q[k], Si, ch.species[s].sigma_sat_pw, 0.0, ch.species[s].kappa_pw, dA);
                }
                // Particle events: species s starts the events with species p >= s (half the rate
                // for p == s, since both particles of such an event count it), so every particle
                // meets its partners at the DEM's rates on average.
                for (std::size_t p = s; p < ns; ++p) {
                    if (p >= st.pair_rate_per_s.size() || st.pair_dA[p].empty()) continue;
                    const double lambda = rate_at(st.pair_rate_per_s[p], st.bin_s, tau) * (p == s ? 0.5 : 1.0);
                    const unsigned np = gsl_ran_poisson(rng.get(), lambda * in.dt_s);
                    for (unsigned e = 0; e < np; ++e) {
                        const auto& partners = inside[p];
                        if (partners.size() < (p == s ? 2u : 1u)) break;
                        std::size_t j;
                        do {
                            j = partners[gsl_rng_uniform_int(rng.get(), partners.size())];
                        } while (j == k);
                        const double dA = st.pair_dA[p][gsl_rng_uniform_int(rng.get(), st.pair_dA[p].size())];
                        const double Sj = charging::sphere_surface(in.species[p].radius_m);
                        const double kappa = p == s ? ch.species[s].kappa_pp_self : ch.pairs[s * ns + p].kappa_pp;
                        const double e0g = p == s ? 0.0 : ch.pairs[s * ns + p].eps0_gamma;
                        const double dq = charging::pair_transfer(q[k], Si, q[j], Sj, e0g, 0.0, kappa, dA);  // Eqs. 14, 17, 18
                        q[k] += dq;
                        q[j] -= dq;
                        ++r.pair_events;
                    }
                }
                r.max_abs_charge_C = std::max(r.max_abs_charge_C, std::abs(q[k]));
            }
        }
    }
    return r;
}

}  // namespace tribo::reduced
