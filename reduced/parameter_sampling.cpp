#include "reduced/parameter_sampling.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace tribo::reduced {

namespace {
constexpr double kZ95 = 1.959963984540054;  // standard normal 97.5% quantile

double split_normal(double lo, double mode, double hi, gsl_rng* rng) {
    const double lower = std::min(lo, hi), upper = std::max(lo, hi);
    if (!(lower <= mode && mode <= upper))
        throw std::invalid_argument("parameter sampling: the avg value lies outside its min-max interval");
    const double z = gsl_ran_ugaussian(rng);
    return mode + z * (z < 0.0 ? mode - lower : upper - mode) / kZ95;
}
}  // namespace

model::ChargeChannel sample_parameter_set(const model::ChargeChannel& lo, const model::ChargeChannel& avg,
                                             const model::ChargeChannel& hi, gsl_rng* rng) {
    if (lo.species.size() != avg.species.size() || hi.species.size() != avg.species.size() ||
        lo.pairs.size() != avg.pairs.size() || hi.pairs.size() != avg.pairs.size())
        throw std::invalid_argument("sample_parameter_set: the three sets do not match");
    model::ChargeChannel c = avg;
    c.name = "sampled";
    for (std::size_t s = 0; s < c.species.size(); ++s) {
        auto& p = c.species[s];
        p.kappa_pw = std::max(0.0, split_normal(lo.species[s].kappa_pw, avg.species[s].kappa_pw, hi.species[s].kappa_pw, rng));
        p.sigma_sat_pw = split_normal(lo.species[s].sigma_sat_pw, avg.species[s].sigma_sat_pw, hi.species[s].sigma_sat_pw, rng);
        p.kappa_pp_self = std::max(0.0, split_normal(lo.species[s].kappa_pp_self, avg.species[s].kappa_pp_self,
                                                     hi.species[s].kappa_pp_self, rng));
    }
    // Pairs a,b and b,a hold one parameter (Gamma_ba = -Gamma_ab): draw for a < b and mirror.
    const std::size_t ns = c.species.size();
    for (std::size_t a = 0; a < ns; ++a)
        for (std::size_t b = a + 1; b < ns; ++b) {
            const std::size_t ab = a * ns + b, ba = b * ns + a;
            c.pairs[ab].kappa_pp = std::max(0.0, split_normal(lo.pairs[ab].kappa_pp, avg.pairs[ab].kappa_pp, hi.pairs[ab].kappa_pp, rng));
            c.pairs[ab].eps0_gamma = split_normal(lo.pairs[ab].eps0_gamma, avg.pairs[ab].eps0_gamma, hi.pairs[ab].eps0_gamma, rng);
            c.pairs[ba].kappa_pp = c.pairs[ab].kappa_pp;
            c.pairs[ba].eps0_gamma = -c.pairs[ab].eps0_gamma;
        }
    return c;
}

PredictionInterval prediction_interval(const PopulationInput& in, const std::vector<model::ChargeChannel>& channels,
                                       int draws, std::uint64_t seed, double level) {
    if (channels.size() != 3) throw std::invalid_argument("prediction_interval: needs the min, avg and max sets");
    if (draws < 2 || !(level > 0.0 && level < 1.0)) throw std::invalid_argument("prediction_interval: draws >= 2, level in (0, 1)");
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), seed);
    std::vector<double> bulk;
    for (int d = 0; d < draws; ++d) {
        const model::ChargeChannel c = sample_parameter_set(channels[0], channels[1], channels[2], rng.get());
        const PopulationEvents ev = generate_population_events(in, gsl_rng_get(rng.get()));
        double sum = 0.0;
        for (double q : replay_population(in, ev, c).exit_charge_C) sum += q;
        bulk.push_back(sum);
    }
    gsl_sort(bulk.data(), 1, bulk.size());
    PredictionInterval p;
    p.level = level;
    p.draws = draws;
    p.low_C = gsl_stats_quantile_from_sorted_data(bulk.data(), 1, bulk.size(), 0.5 * (1.0 - level));
    p.median_C = gsl_stats_quantile_from_sorted_data(bulk.data(), 1, bulk.size(), 0.5);
    p.high_C = gsl_stats_quantile_from_sorted_data(bulk.data(), 1, bulk.size(), 0.5 * (1.0 + level));
    return p;
}

}  // namespace tribo::reduced
