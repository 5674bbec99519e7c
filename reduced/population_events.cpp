// Pass 1 of the population balance (population.h): every random draw, independent of charge.
#include "reduced/population.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>

namespace tribo::reduced {

namespace {
using Rng = std::unique_ptr<gsl_rng, void (*)(gsl_rng*)>;

// Event times in [0, T) of a Poisson process whose rate is rates[b] on [b bin, (b+1) bin) (the
// last rate beyond), by inversion of the cumulative hazard: each gap is an Exp(1) draw E, and the
// next event lies where the integral of the rate from the last one reaches E (walking the bins).
// Exact for piecewise-constant rates, one logarithm per event and none per empty bin.
template <class Emit>
void poisson_times(gsl_rng* rng, const std::vector<double>& rates, double bin_s, double scale, double T, Emit emit) {
    if (rates.empty()) return;
    std::size_t b = 0;
    double t = 0.0;
    double E = -std::log(gsl_rng_uniform_pos(rng));
    while (t < T) {
        const bool last = b + 1 >= rates.size();
        const double lambda = scale * rates[std::min(b, rates.size() - 1)];
        const double hi = last ? T : std::min(T, (b + 1) * bin_s);
        const double hazard = lambda * (hi - t);  // integral of the rate to the bin's end
        if (lambda > 0.0 && E < hazard) {
            t += E / lambda;
            emit(t);
            E = -std::log(gsl_rng_uniform_pos(rng));
            continue;
        }
        E -= hazard;
        t = hi;
        if (last) break;
        ++b;
    }
}

struct Candidate {
    double t_s;
    std::uint32_t i;
    int partner_species;
    double dA_m2;
};

// The fraction of species s's residence time during which at least one particle of species p
// (another one, for p == s) is inside: an exact sweep over the entries and exits.
std::vector<std::vector<double>> partner_presence(const PopulationInput& in, const std::vector<double>& residence) {
    const std::size_t ns = in.species.size(), n = in.feed_species.size();
    std::vector<std::pair<double, int>> changes;  // (time, +/- (species + 1))
    for (std::size_t k = 0; k < n; ++k) {
        changes.push_back({in.feed_time_s[k], in.feed_species[k] + 1});
        changes.push_back({in.feed_time_s[k] + residence[k], -(in.feed_species[k] + 1)});
    }
    std::sort(changes.begin(), changes.end());
    std::vector<int> inside(ns, 0);
    std::vector<std::vector<double>> with(ns, std::vector<double>(ns, 0.0));
    std::vector<double> total(ns, 0.0);
    for (std::size_t e = 0; e + 1 < changes.size(); ++e) {
        const int sp = std::abs(changes[e].second) - 1;
        inside[sp] += changes[e].second > 0 ? 1 : -1;
        const double dt = changes[e + 1].first - changes[e].first;
        for (std::size_t s = 0; s < ns; ++s) {
            total[s] += inside[s] * dt;
            for (std::size_t p = 0; p < ns; ++p)
                if (inside[p] >= (p == s ? 2 : 1)) with[s][p] += inside[s] * dt;
        }
    }
    for (std::size_t s = 0; s < ns; ++s)
        for (std::size_t p = 0; p < ns; ++p) with[s][p] = total[s] > 0.0 ? with[s][p] / total[s] : 0.0;
    return with;
}

}  // namespace

void check_population_input(const PopulationInput& in) {
    const std::size_t ns = in.species.size(), n = in.feed_species.size();
    if (in.feed_time_s.size() != n) throw std::invalid_argument("population: feed times and species differ in length");
    if (!in.initial_charge_C.empty() && in.initial_charge_C.size() != n)
        throw std::invalid_argument("population: initial charges given for some particles only");
    for (int s : in.feed_species)
        if (s < 0 || static_cast<std::size_t>(s) >= ns) throw std::invalid_argument("population: a species index out of range");
    auto positive = [](const std::vector<double>& r) { return std::any_of(r.begin(), r.end(), [](double x) { return x > 0.0; }); };
    for (const SpeciesStatistics& st : in.species) {
        if (st.residence_s.empty()) throw std::invalid_argument("population: a species without residence times");
        if (!(st.bin_s > 0.0)) throw std::invalid_argument("population: the rate bins need a positive width");
        if (positive(st.wall_rate_per_s) && st.wall_dA.empty()) throw std::invalid_argument("population: wall events without a dA distribution");
        for (std::size_t p = 0; p < st.pair_rate_per_s.size(); ++p)
            if (positive(st.pair_rate_per_s[p]) && (p >= st.pair_dA.size() || st.pair_dA[p].empty()))
                throw std::invalid_argument("population: particle events without a dA distribution");
    }
}

PopulationEvents generate_population_events(const PopulationInput& in, std::uint64_t seed) {
    check_population_input(in);
    const std::size_t ns = in.species.size(), n = in.feed_species.size();
    Rng rng(gsl_rng_alloc(gsl_rng_taus2), gsl_rng_free);
    gsl_rng_set(rng.get(), static_cast<unsigned long>(seed ^ (seed >> 32)));  // taus2 keeps 32 bits: fold the high half in

    PopulationEvents ev;
    ev.residence_s.resize(n);
    ev.wall_begin.assign(1, 0);
    for (std::size_t k = 0; k < n; ++k) {
        const SpeciesStatistics& st = in.species[in.feed_species[k]];
        ev.residence_s[k] = st.residence_s[gsl_rng_uniform_int(rng.get(), st.residence_s.size())];
    }
    // The DEM's particle-event rates are per second of residence, alone or not; events drawn
    // while no partner is inside are dropped below, so the rates are raised by the presence
    // fraction to keep the DEM's mean rate.
    ev.partner_presence = partner_presence(in, ev.residence_s);
    std::vector<Candidate> candidates;
    for (std::size_t k = 0; k < n; ++k) {
        const int s = in.feed_species[k];
        const SpeciesStatistics& st = in.species[s];
        const double T = ev.residence_s[k];
        if (!st.wall_dA.empty())
            poisson_times(rng.get(), st.wall_rate_per_s, st.bin_s, 1.0, T, [&](double tau) {
                ev.wall_tau_s.push_back(tau);
                ev.wall_dA_m2.push_back(st.wall_dA.quantile(gsl_rng_uniform(rng.get())));
            });
        ev.wall_begin.push_back(ev.wall_tau_s.size());
        // Species s starts the events with species p >= s, at half the rate for p == s (both
        // particles of such an event count it), so every particle meets partners at the DEM's rates.
        for (std::size_t p = s; p < ns && p < st.pair_rate_per_s.size(); ++p) {
            if (st.pair_dA[p].empty()) continue;
            const double presence = ev.partner_presence[s][p];
            if (!(presence > 0.0)) continue;
            poisson_times(rng.get(), st.pair_rate_per_s[p], st.bin_s, (p == std::size_t(s) ? 0.5 : 1.0) / presence, T, [&](double tau) {
                candidates.push_back({in.feed_time_s[k] + tau, static_cast<std::uint32_t>(k), static_cast<int>(p),
                                      st.pair_dA[p].quantile(gsl_rng_uniform(rng.get()))});
            });
        }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.t_s < b.t_s || (a.t_s == b.t_s && a.i < b.i); });

    // Sweep entries and exits in time order to know who is inside at each candidate's time.
    std::vector<std::size_t> by_entry(n), by_exit(n);
    std::iota(by_entry.begin(), by_entry.end(), 0);
    std::iota(by_exit.begin(), by_exit.end(), 0);
    auto leave = [&](std::size_t k) { return in.feed_time_s[k] + ev.residence_s[k]; };
    std::stable_sort(by_entry.begin(), by_entry.end(), [&](auto a, auto b) { return in.feed_time_s[a] < in.feed_time_s[b]; });
    std::stable_sort(by_exit.begin(), by_exit.end(), [&](auto a, auto b) { return leave(a) < leave(b); });
    std::vector<std::vector<std::uint32_t>> inside(ns);
    std::vector<std::size_t> slot(n, std::numeric_limits<std::size_t>::max());
    std::size_t next_in = 0, next_out = 0;
    for (const Candidate& c : candidates) {
        while (next_in < n && in.feed_time_s[by_entry[next_in]] <= c.t_s) {
            const std::size_t k = by_entry[next_in++];
            auto& list = inside[in.feed_species[k]];
            slot[k] = list.size();
            list.push_back(static_cast<std::uint32_t>(k));
        }
        while (next_out < n && leave(by_exit[next_out]) <= c.t_s) {
            const std::size_t k = by_exit[next_out++];
            if (slot[k] == std::numeric_limits<std::size_t>::max()) continue;
            auto& list = inside[in.feed_species[k]];
            slot[list.back()] = slot[k];
            list[slot[k]] = list.back();
            list.pop_back();
            slot[k] = std::numeric_limits<std::size_t>::max();
        }
        const auto& partners = inside[c.partner_species];
        const bool self = c.partner_species == in.feed_species[c.i];
        if (partners.size() < (self ? 2u : 1u)) {
            ++ev.unmatched_pair_events;
            continue;
        }
        std::uint32_t j;
        do {
            j = partners[gsl_rng_uniform_int(rng.get(), partners.size())];
        } while (j == c.i);
        ev.pairs.push_back({c.t_s, c.i, j, c.dA_m2});
    }
    return ev;
}

}  // namespace tribo::reduced
