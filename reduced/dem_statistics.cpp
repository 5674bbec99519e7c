#include "reduced/dem_statistics.h"

#include "cases/csv_table.h"
#include "cases/input_error.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace tribo::reduced {

namespace {
int species_index(const cases::DemCase& c, const std::string& name, const std::string& file) {
    for (std::size_t s = 0; s < c.species.size(); ++s)
        if (c.species[s].name == name) return static_cast<int>(s);
    throw InputError(file, "species", name, "not a species of the case " + c.path);
}
}  // namespace

PopulationInput read_dem_statistics(const std::string& dir, const cases::DemCase& c) {
    const std::string pfile = dir + "/particles.csv", sfile = dir + "/contact_stats.csv",
                      dfile = dir + "/dA_distribution.csv";
    const cases::CsvTable parts = cases::CsvTable::load(pfile);
    const cases::CsvTable stats = cases::CsvTable::load(sfile);
    const cases::CsvTable dist = cases::CsvTable::load(dfile);
    const std::size_t ns = c.species.size();
    PopulationInput in;
    in.species.resize(ns);
    for (std::size_t s = 0; s < ns; ++s) {
        in.species[s].radius_m = c.species[s].radius_m;
        in.species[s].pair_rate_per_s.assign(ns, {});
        in.species[s].pair_dA.assign(ns, {});
    }
    // Feed order, entry times and the residence-time sample (particles that left).
    std::vector<std::pair<double, int>> feed;
    for (std::size_t k = 0; k < parts.rows(); ++k) {
        const int s = species_index(c, parts.text(k, "species"), pfile);
        feed.push_back({parts.number(k, "t_insert_s"), s});
        if (!parts.text(k, "residence_s").empty()) in.species[s].residence_s.push_back(parts.number(k, "residence_s"));
    }
    std::stable_sort(feed.begin(), feed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [t, s] : feed) in.feed_time_s.push_back(t), in.feed_species.push_back(s);
    // Event rates per bin of time since entry (the all-times rows, t_hi = inf, are skipped).
    auto partner_index = [&](const std::string& name, const std::string& file) {
        return name == "wall" ? -1 : species_index(c, name, file);
    };
    for (std::size_t k = 0; k < stats.rows(); ++k) {
        if (stats.text(k, "t_since_entry_hi_s") == "inf") continue;
        const int s = species_index(c, stats.text(k, "species"), sfile);
        const int p = partner_index(stats.text(k, "partner"), sfile);
        const double lo = stats.number(k, "t_since_entry_lo_s"), hi = stats.number(k, "t_since_entry_hi_s");
        const double rate = stats.text(k, "rate_per_s").empty() ? 0.0 : stats.number(k, "rate_per_s");
        if (!(hi > lo) || rate < 0.0)
            throw InputError(sfile, "rate_per_s", stats.text(k, "rate_per_s"), "needs hi > lo and a rate >= 0");
        SpeciesStatistics& st = in.species[s];
        std::vector<double>& rates = p < 0 ? st.wall_rate_per_s : st.pair_rate_per_s[p];
        const std::size_t bin = static_cast<std::size_t>(std::lround(lo / (hi - lo)));
        if (rates.empty()) st.bin_s = hi - lo;
        if (std::abs((hi - lo) - st.bin_s) > 1e-9 || bin != rates.size())
            throw InputError(sfile, "t_since_entry_lo_s", stats.text(k, "t_since_entry_lo_s"),
                             "bins must be of one width and in order");
        rates.push_back(rate);
    }
    // dA per event: the quantile function per species and partner.
    std::map<std::pair<int, int>, std::vector<double>> quantiles;
    for (std::size_t k = 0; k < dist.rows(); ++k) {
        const int s = species_index(c, dist.text(k, "species"), dfile);
        const int p = partner_index(dist.text(k, "partner"), dfile);
        const double dA = dist.number(k, "dA_m2");
        if (!(dA >= 0.0)) throw InputError(dfile, "dA_m2", dist.text(k, "dA_m2"), "must be >= 0");
        quantiles[{s, p}].push_back(dA);
    }
    for (auto& [key, q] : quantiles) {
        if (!std::is_sorted(q.begin(), q.end()))
            throw InputError(dfile, "dA_m2", c.species[key.first].name, "quantiles must not decrease");
        SpeciesStatistics& st = in.species[key.first];
        (key.second < 0 ? st.wall_dA : st.pair_dA[key.second]) = EmpiricalDistribution::from_quantiles(std::move(q));
    }
    for (std::size_t s = 0; s < ns; ++s)
        if (in.species[s].residence_s.empty())
            throw InputError(pfile, "residence_s", c.species[s].name, "no particle of this species left");
    return in;
}

DemBulk read_dem_bulk(const std::string& dir) {
    const std::string pfile = dir + "/particles.csv";
    const cases::CsvTable parts = cases::CsvTable::load(pfile);
    DemBulk b;
    for (const char* ch : {"min", "avg", "max"}) {
        const std::string col = std::string("q_exit_") + ch + "_C";
        if (!parts.has_column(col)) continue;
        double sum = 0.0;
        for (std::size_t k = 0; k < parts.rows(); ++k)
            if (!parts.text(k, col).empty()) sum += parts.number(k, col);
        b.channels.push_back(ch);
        b.bulk_exit_C.push_back(sum);
    }
    return b;
}

}  // namespace tribo::reduced
