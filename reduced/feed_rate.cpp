#include "reduced/feed_rate.h"

#include "input/toml_access.h"
#include "model/dem_result_files.h"
#include "model/input_error.h"
#include "reduced/dem_files.h"
#include "reduced/dem_statistics.h"

#include <gsl/gsl_fit.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tribo::reduced {

namespace {
double steady_holdup(const std::vector<double>& entry, const std::vector<double>& exit) {
    if (entry.empty()) return 0.0;
    double lo = *std::min_element(exit.begin(), exit.end());
    double hi = *std::max_element(entry.begin(), entry.end());
    if (!(hi > lo)) lo = *std::min_element(entry.begin(), entry.end()), hi = *std::max_element(exit.begin(), exit.end());
    double inside = 0.0;  // integral of the count over [lo, hi]
    for (std::size_t k = 0; k < entry.size(); ++k) inside += std::max(0.0, std::min(exit[k], hi) - std::max(entry[k], lo));
    return inside / (hi - lo);
}

LinearFit fit(const std::vector<double>& H, const std::vector<double>& y) {
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(H.data(), 1, y.data(), 1, H.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    LinearFit f;
    f.c0 = c0, f.c1 = c1;
    f.se0 = std::sqrt(std::max(0.0, cov00)), f.se1 = std::sqrt(std::max(0.0, cov11));
    return f;
}
}  // namespace

FeedRun read_feed_run(const std::string& dir, const model::DemCase& c) {
    FeedRun r;
    r.dir = dir;
    r.input = read_dem_statistics(dir, c);
    const input::TomlDocument doc = input::parse_toml_file(dir + "/case.toml");
    r.feed_rate_per_s = input::require_number(doc, input::require_table(doc, doc.root, "", "feed"), "feed", "rate_per_s");
    const std::size_t ns = c.species.size();
    const std::string pfile = dir + "/" + std::string(model::particles_file),
                      sfile = dir + "/" + std::string(model::contact_stats_file);
    const input::CsvTable parts = load_particles(pfile, c);
    std::vector<double> entry, exit;
    for (std::size_t k = 0; k < parts.rows(); ++k)
        if (const auto t_exit = parts.optional_number(k, "t_exit_s")) entry.push_back(parts.number(k, "t_insert_s")), exit.push_back(*t_exit);
    r.holdup = steady_holdup(entry, exit);
    const DemBulk bulk = read_dem_bulk(dir, c);
    r.channels = bulk.channels;
    r.dem_bulk_C = bulk.bulk_exit_C;
    for (const auto& s : r.input.species) r.residence_mean_s.push_back(gsl_stats_mean(s.residence_s.data(), 1, s.residence_s.size()));
    // The all-times rows (t_hi = inf) of contact_stats.csv: events per second of residence.
    r.wall_rate_per_s.assign(ns, 0.0);
    r.pair_rate_per_s.assign(ns, std::vector<double>(ns, 0.0));
    const model::ContactStatistics stats = load_contact_stats(sfile, c);
    std::vector<bool> has_wall(ns, false);
    for (const model::ContactStatisticsRow& row : stats.rows) {
        if (!row.all_times()) continue;
        if (row.partner < 0) has_wall[row.species] = true;
        if (!row.rate_per_s) continue;  // no exposure
        (row.partner < 0 ? r.wall_rate_per_s[row.species] : r.pair_rate_per_s[row.species][row.partner]) = *row.rate_per_s;
    }
    // Without its all-times wall row a species would seem never to touch the wall.
    for (std::size_t s = 0; s < ns; ++s)
        if (!has_wall[s])
            throw InputError(sfile, "species", c.species[s].name, "has no all-times wall row (partner wall, t_since_entry_hi_s = inf)");
    return r;
}

FeedModel fit_feed_model(const std::vector<FeedRun>& runs) {
    if (runs.size() < 2) throw std::invalid_argument("feed model: needs DEM runs at two feed rates or more");
    std::vector<double> H;
    for (const auto& r : runs) H.push_back(r.holdup);
    if (*std::max_element(H.begin(), H.end()) - *std::min_element(H.begin(), H.end()) <= 0.0)
        throw std::invalid_argument("feed model: the runs have one hold-up; use different feed rates");
    const std::size_t ns = runs[0].input.species.size();
    FeedModel m;
    std::vector<double> y(runs.size());
    auto fit_of = [&](auto value) {
        for (std::size_t k = 0; k < runs.size(); ++k) y[k] = value(runs[k]);
        return fit(H, y);
    };
    m.pair_rate.resize(ns);
    double total = 0.0;
    for (std::size_t s = 0; s < ns; ++s) {
        m.residence_s.push_back(fit_of([s](const FeedRun& r) { return r.residence_mean_s[s]; }));
        m.wall_rate.push_back(fit_of([s](const FeedRun& r) { return r.wall_rate_per_s[s]; }));
        for (std::size_t p = 0; p < ns; ++p) m.pair_rate[s].push_back(fit_of([s, p](const FeedRun& r) { return r.pair_rate_per_s[s][p]; }));
        const double count = static_cast<double>(std::count(runs[0].input.feed_species.begin(), runs[0].input.feed_species.end(), int(s)));
        m.species_fraction.push_back(count);
        total += count;
    }
    for (double& x : m.species_fraction) x /= total;
    return m;
}

double holdup_at_feed(const FeedModel& m, double F) {
    // H = F (a + b H) with a = sum x_s c0_s, b = sum x_s c1_s (linear in H: solved exactly).
    double a = 0.0, b = 0.0;
    for (std::size_t s = 0; s < m.residence_s.size(); ++s) a += m.species_fraction[s] * m.residence_s[s].c0, b += m.species_fraction[s] * m.residence_s[s].c1;
    const double denominator = 1.0 - F * b;
    if (!(denominator > 0.0) || !(a > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return F * a / denominator;
}

PopulationInput input_at_feed(const FeedModel& m, const FeedRun& base, double F) {
    const double H = holdup_at_feed(m, F);
    if (std::isnan(H)) throw std::invalid_argument("feed model: no steady hold-up at this feed rate (the charger clogs)");
    PopulationInput in = base.input;
    const std::size_t ns = in.species.size();
    auto ratio = [](const LinearFit& f, double H_new, double H_old) {
        const double old = f.at(H_old);
        if (old == 0.0 && f.at(H_new) == 0.0) return 1.0;  // a process the runs never saw
        if (!(old > 0.0)) throw std::invalid_argument("feed model: a fitted rate or residence is not positive at the base run's hold-up");
        return std::max(0.0, f.at(H_new)) / old;
    };
    for (std::size_t s = 0; s < ns; ++s) {
        SpeciesStatistics& st = in.species[s];
        const double stretch = ratio(m.residence_s[s], H, base.holdup);
        for (double& t : st.residence_s) t *= stretch;
        st.bin_s *= stretch;
        const double w = ratio(m.wall_rate[s], H, base.holdup);
        for (double& r : st.wall_rate_per_s) r *= w;
        for (std::size_t p = 0; p < ns && p < st.pair_rate_per_s.size(); ++p) {
            const double g = ratio(m.pair_rate[s][p], H, base.holdup);
            for (double& r : st.pair_rate_per_s[p]) r *= g;
        }
    }
    for (std::size_t k = 0; k < in.feed_time_s.size(); ++k) in.feed_time_s[k] = static_cast<double>(k) / F;
    return in;
}

}  // namespace tribo::reduced
