#include "reduced/dem_statistics.h"

#include "cases/csv_table.h"
#include "cases/input_error.h"

#include <fmt/format.h>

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
        if (!parts.text(k, "residence_s").empty()) {
            const double r = parts.number(k, "residence_s");
            if (!(r > 0.0) || !std::isfinite(r)) throw InputError(pfile, "residence_s", parts.text(k, "residence_s"), "must be positive and finite");
            in.species[s].residence_s.push_back(r);
        }
    }
    std::stable_sort(feed.begin(), feed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [t, s] : feed) in.feed_time_s.push_back(t), in.feed_species.push_back(s);
    // Event rates per bin of time since entry (the all-times rows, t_hi = inf, are skipped).
    auto partner_index = [&](const std::string& name, const std::string& file) {
        return name == "wall" ? -1 : species_index(c, name, file);
    };
    double bin_s = -1.0;
    for (std::size_t k = 0; k < stats.rows(); ++k) {
        if (stats.text(k, "t_since_entry_hi_s") == "inf") continue;
        const int s = species_index(c, stats.text(k, "species"), sfile);
        const int p = partner_index(stats.text(k, "partner"), sfile);
        const double lo = stats.number(k, "t_since_entry_lo_s"), hi = stats.number(k, "t_since_entry_hi_s");
        const double rate = stats.text(k, "rate_per_s").empty() ? 0.0 : stats.number(k, "rate_per_s");
        if (!(hi > lo) || !(rate >= 0.0) || !std::isfinite(rate) || !std::isfinite(hi))
            throw InputError(sfile, "rate_per_s", stats.text(k, "rate_per_s"), "needs lo < hi and a finite rate >= 0");
        SpeciesStatistics& st = in.species[s];
        std::vector<double>& rates = p < 0 ? st.wall_rate_per_s : st.pair_rate_per_s[p];
        if (bin_s < 0.0) bin_s = hi - lo;  // one width for the whole file
        if (std::abs((hi - lo) - bin_s) > 1e-9 || std::abs(lo - rates.size() * bin_s) > 1e-9)
            throw InputError(sfile, "t_since_entry_lo_s", stats.text(k, "t_since_entry_lo_s"),
                             fmt::format("bins must be of one width ({} s) and follow each other from 0", bin_s));
        st.bin_s = bin_s;
        rates.push_back(rate);
    }
    // dA per event: the quantile function per species and partner.
    std::map<std::pair<int, int>, std::vector<double>> quantiles, levels;
    for (std::size_t k = 0; k < dist.rows(); ++k) {
        const int s = species_index(c, dist.text(k, "species"), dfile);
        const int p = partner_index(dist.text(k, "partner"), dfile);
        const double dA = dist.number(k, "dA_m2");
        if (!(dA >= 0.0) || !std::isfinite(dA)) throw InputError(dfile, "dA_m2", dist.text(k, "dA_m2"), "must be finite and >= 0");
        quantiles[{s, p}].push_back(dA);
        levels[{s, p}].push_back(dist.number(k, "level"));
    }
    auto group_name = [&](const std::pair<int, int>& key) {
        return c.species[key.first].name + "," + (key.second < 0 ? std::string("wall") : c.species[key.second].name);
    };
    for (auto& [key, q] : quantiles) {
        const auto& lv = levels[key];
        for (std::size_t k = 0; k < lv.size(); ++k)  // evenly spaced levels 0 .. 1 (printed to 2 decimals)
            if (std::abs(lv[k] - (lv.size() == 1 ? 0.0 : double(k) / (lv.size() - 1))) > 0.006)
                throw InputError(dfile, "level", fmt::format("{} ({})", lv[k], group_name(key)), "levels must run evenly from 0 to 1");
        if (!std::is_sorted(q.begin(), q.end()))
            throw InputError(dfile, "dA_m2", group_name(key), "quantiles must not decrease");
        SpeciesStatistics& st = in.species[key.first];
        (key.second < 0 ? st.wall_dA : st.pair_dA[key.second]) = EmpiricalDistribution::from_quantiles(std::move(q));
    }
    for (std::size_t s = 0; s < ns; ++s) {
        const SpeciesStatistics& st = in.species[s];
        if (st.residence_s.empty()) throw InputError(pfile, "residence_s", c.species[s].name, "no particle of this species left");
        // Events without a dA distribution would silently move no charge.
        auto positive = [](const std::vector<double>& r) { return std::any_of(r.begin(), r.end(), [](double x) { return x > 0.0; }); };
        if (positive(st.wall_rate_per_s) && st.wall_dA.empty())
            throw InputError(dfile, "species,partner", c.species[s].name + ",wall", "wall events in " + sfile + " but no dA distribution");
        for (std::size_t p = 0; p < ns; ++p)
            if (positive(st.pair_rate_per_s[p]) && st.pair_dA[p].empty())
                throw InputError(dfile, "species,partner", c.species[s].name + "," + c.species[p].name,
                                 "particle events in " + sfile + " but no dA distribution");
    }
    return in;
}

int channel_index(const std::vector<std::string>& names, const std::string& name) {
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name) return static_cast<int>(k);
    return -1;
}

bool are_corners(const std::vector<std::string>& names) {
    return names == std::vector<std::string>{"min", "avg", "max"};
}

double DemBulk::of(const std::string& channel) const {
    const int k = channel_index(channels, channel);
    return k < 0 ? std::nan("") : bulk_exit_C[k];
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
