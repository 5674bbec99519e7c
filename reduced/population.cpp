// Pass 2 of the population balance (population.h): charge moved for one parameter set.
#include "reduced/population.h"

#include "dem/charging/transfer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tribo::reduced {

namespace {
// One particle's progress through its own wall events.
struct ParticleState {
    double q = 0.0;
    std::size_t next_wall = 0;   // index into the event arrays
    std::size_t next_record = 0; // index into the record times
};
}  // namespace

PopulationResult replay_population(const PopulationInput& in, const PopulationEvents& ev, const model::ChargeChannel& ch,
                                   const PopulationOptions& opt) {
    const std::size_t ns = in.species.size(), n = in.feed_species.size();
    if (ch.species.size() != ns || ch.pairs.size() != ns * ns || ev.residence_s.size() != n || ev.wall_begin.size() != n + 1)
        throw std::invalid_argument("population: inputs, events and parameter set do not match");
    if (!std::is_sorted(opt.record_tau_s.begin(), opt.record_tau_s.end()))
        throw std::invalid_argument("population: record times must increase");
    PopulationResult r;
    r.residence_s = ev.residence_s;
    r.charge_at_tau_C.assign(opt.record_tau_s.size(), std::vector<double>(n, std::numeric_limits<double>::quiet_NaN()));
    std::vector<double> surface(ns);
    for (std::size_t s = 0; s < ns; ++s) surface[s] = charging::sphere_surface(in.species[s].radius_m);

    std::vector<ParticleState> state(n);
    for (std::size_t k = 0; k < n; ++k) {
        state[k].q = in.initial_charge_C.empty() ? ch.species[in.feed_species[k]].initial_charge : in.initial_charge_C.at(k);
        state[k].next_wall = ev.wall_begin[k];
    }
    // Exact relaxation towards q* = S sigma_sat over a summed area increase (Eqs. 13, 16).
    auto relax = [&](std::size_t k, double dA_sum) {
        if (!opt.walls_charge || dA_sum == 0.0) return;
        const int s = in.feed_species[k];
        state[k].q += charging::wall_transfer(state[k].q, surface[s], ch.species[s].sigma_sat_pw, 0.0, ch.species[s].kappa_pw, dA_sum);
    };
    // Bring particle k to time tau since its entry: its wall events up to tau, recording on the way.
    auto advance = [&](std::size_t k, double tau) {
        ParticleState& p = state[k];
        const std::size_t end = ev.wall_begin[k + 1];
        double pending = 0.0;
        for (;;) {
            const double t_wall = p.next_wall < end ? ev.wall_tau_s[p.next_wall] : std::numeric_limits<double>::infinity();
            const double t_rec = p.next_record < opt.record_tau_s.size() ? opt.record_tau_s[p.next_record]
                                                                          : std::numeric_limits<double>::infinity();
            if (t_wall <= t_rec) {
                if (t_wall > tau) break;
                pending += ev.wall_dA_m2[p.next_wall++];
            } else {
                if (t_rec > tau) break;
                relax(k, pending);
                pending = 0.0;
                r.charge_at_tau_C[p.next_record++][k] = p.q;
            }
        }
        relax(k, pending);
    };

    for (const PairEvent& e : ev.pairs) {
        advance(e.i, e.t_s - in.feed_time_s[e.i]);
        advance(e.j, e.t_s - in.feed_time_s[e.j]);
        const int a = in.feed_species[e.i], b = in.feed_species[e.j];
        const double kappa = a == b ? ch.species[a].kappa_pp_self : ch.pairs[a * ns + b].kappa_pp;
        const double e0g = a == b ? 0.0 : ch.pairs[a * ns + b].eps0_gamma;
        const double dq = charging::pair_transfer(state[e.i].q, surface[a], state[e.j].q, surface[b], e0g, 0.0, kappa, e.dA_m2);  // Eqs. 14, 17, 18
        state[e.i].q += dq;
        state[e.j].q -= dq;
        r.max_abs_charge_C = std::max({r.max_abs_charge_C, std::abs(state[e.i].q), std::abs(state[e.j].q)});
    }
    r.exit_charge_C.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        advance(k, ev.residence_s[k]);
        r.exit_charge_C[k] = state[k].q;
        r.max_abs_charge_C = std::max(r.max_abs_charge_C, std::abs(state[k].q));
    }
    r.wall_events = static_cast<long>(ev.wall_tau_s.size());
    r.pair_events = static_cast<long>(ev.pairs.size());
    return r;
}

PopulationResult run_population(const PopulationInput& in, const model::ChargeChannel& channel, std::uint64_t seed,
                                bool walls_charge) {
    PopulationOptions opt;
    opt.walls_charge = walls_charge;
    return replay_population(in, generate_population_events(in, seed), channel, opt);
}

}  // namespace tribo::reduced
