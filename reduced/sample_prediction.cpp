#include "reduced/sample_prediction.h"

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tribo::reduced {

namespace {
std::array<double, 5> quantiles_of(std::vector<double>& v) {
    std::array<double, 5> q;
    q.fill(std::numeric_limits<double>::quiet_NaN());
    if (v.empty()) return q;
    gsl_sort(v.data(), 1, v.size());
    for (std::size_t l = 0; l < kBandLevels.size(); ++l) q[l] = gsl_stats_quantile_from_sorted_data(v.data(), 1, v.size(), kBandLevels[l]);
    return q;
}
double mean_of(const std::vector<double>& v) {
    return v.empty() ? std::numeric_limits<double>::quiet_NaN() : gsl_stats_mean(v.data(), 1, v.size());
}
}  // namespace

SamplePrediction predict_sample(const PopulationInput& in, const std::vector<model::ChargeChannel>& channels,
                                const PredictionOptions& o) {
    if (o.replicates < 1) throw std::invalid_argument("predict_sample: at least one replicate");
    const std::size_t ns = in.species.size(), n = in.feed_species.size(), ng = o.record_tau_s.size();
    SamplePrediction out;
    out.sets.resize(channels.size());
    // Pooled over replicates: [set][species][grid] charges, and [set][species] exit charges.
    std::vector<std::vector<std::vector<std::vector<double>>>> at(channels.size(),
        std::vector<std::vector<std::vector<double>>>(ns, std::vector<std::vector<double>>(ng)));
    std::vector<std::vector<std::vector<double>>> exits(channels.size(), std::vector<std::vector<double>>(ns));
    PopulationOptions popt;
    popt.record_tau_s = o.record_tau_s;
    for (int r = 0; r < o.replicates; ++r) {
        const PopulationEvents ev = generate_population_events(in, o.seed + static_cast<std::uint64_t>(r));
        out.wall_events += static_cast<long>(ev.wall_tau_s.size());
        out.pair_events += static_cast<long>(ev.pairs.size());
        out.unmatched_pair_events += ev.unmatched_pair_events;
        for (std::size_t c = 0; c < channels.size(); ++c) {
            const PopulationResult res = replay_population(in, ev, channels[c], popt);
            double bulk = 0.0;
            for (std::size_t k = 0; k < n; ++k) {
                bulk += res.exit_charge_C[k];
                if (o.exit_distribution) exits[c][in.feed_species[k]].push_back(res.exit_charge_C[k]);
                for (std::size_t g = 0; g < ng; ++g)
                    if (!std::isnan(res.charge_at_tau_C[g][k])) at[c][in.feed_species[k]][g].push_back(res.charge_at_tau_C[g][k]);
            }
            out.sets[c].bulk_C.push_back(bulk);
        }
    }
    for (std::size_t c = 0; c < channels.size(); ++c) {
        SetPrediction& sp = out.sets[c];
        sp.channel = channels[c].name;
        sp.bulk_mean_C = gsl_stats_mean(sp.bulk_C.data(), 1, sp.bulk_C.size());
        sp.bulk_sd_C = sp.bulk_C.size() > 1 ? gsl_stats_sd(sp.bulk_C.data(), 1, sp.bulk_C.size()) : 0.0;
        sp.bulk_se_C = sp.bulk_sd_C / std::sqrt(double(sp.bulk_C.size()));
        for (std::size_t s = 0; s < ns; ++s) {
            sp.exit_mean_C.push_back(mean_of(exits[c][s]));
            sp.exit_quantile_C.push_back(quantiles_of(exits[c][s]));
            if (ng == 0) continue;
            ChargeBand b;
            b.tau_s = o.record_tau_s;
            for (std::size_t g = 0; g < ng; ++g) {
                b.count.push_back(static_cast<int>(at[c][s][g].size()));
                b.mean_C.push_back(mean_of(at[c][s][g]));
                b.quantile_C.push_back(quantiles_of(at[c][s][g]));
            }
            sp.bands.push_back(std::move(b));
        }
    }
    return out;
}

std::vector<double> residence_grid(const PopulationInput& in, int points) {
    double longest = 0.0;
    for (const auto& s : in.species)
        for (double t : s.residence_s) longest = std::max(longest, t);
    std::vector<double> g;
    for (int k = 0; k < points; ++k) g.push_back(longest * k / (points - 1));
    return g;
}

}  // namespace tribo::reduced
