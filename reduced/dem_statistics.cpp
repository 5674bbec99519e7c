#include "reduced/dem_statistics.h"

#include "model/dem_result_files.h"
#include "model/input_error.h"
#include "reduced/dem_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace tribo::reduced {

PopulationInput read_dem_statistics(const std::string& dir, const model::DemCase& c) {
    const std::string pfile = dir + "/" + std::string(model::particles_file),
                      sfile = dir + "/" + std::string(model::contact_stats_file),
                      dfile = dir + "/" + std::string(model::dA_distribution_file);
    const input::CsvTable parts = load_particles(pfile, c);
    const model::ContactStatistics stats = load_contact_stats(sfile, c);
    const input::CsvTable dist = load_dA_distribution(dfile, c);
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
        const int s = species_of(parts, k, "species", c);
        feed.push_back({parts.number(k, "t_insert_s"), s});
        if (const auto r = parts.optional_number(k, "residence_s", input::range::positive)) in.species[s].residence_s.push_back(*r);
    }
    std::stable_sort(feed.begin(), feed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [t, s] : feed) in.feed_time_s.push_back(t), in.feed_species.push_back(s);
    // Event rates per bin of time since entry (the all-times rows, t_hi = inf, are skipped);
    // load_contact_stats has checked the bins (one width, following each other from 0) and the
    // rates (>= 0, empty only without exposure).
    for (const model::ContactStatisticsRow& row : stats.rows) {
        if (row.all_times()) continue;
        SpeciesStatistics& st = in.species[row.species];
        std::vector<double>& rates = row.partner < 0 ? st.wall_rate_per_s : st.pair_rate_per_s[row.partner];
        st.bin_s = stats.bin_s;
        rates.push_back(row.rate_per_s.value_or(0.0));
    }
    // dA per event: the quantile function per species and partner.
    std::map<std::pair<int, int>, std::vector<double>> quantiles, levels;
    for (std::size_t k = 0; k < dist.rows(); ++k) {
        const int s = species_of(dist, k, "species", c);
        const int p = partner_of(dist, k, "partner", c);
        quantiles[{s, p}].push_back(dist.number(k, "dA_m2", input::range::non_negative));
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

DemBulk read_dem_bulk(const std::string& dir, const model::DemCase& c) {
    const input::CsvTable parts = load_particles(dir + "/" + std::string(model::particles_file), c);
    DemBulk b;
    for (const char* ch : {"min", "avg", "max"}) {
        const std::string col = std::string("q_exit_") + ch + "_C";
        if (!parts.has_column(col)) continue;
        double sum = 0.0;
        for (std::size_t k = 0; k < parts.rows(); ++k)
            if (const auto q = parts.optional_number(k, col)) sum += *q;
        b.channels.push_back(ch);
        b.bulk_exit_C.push_back(sum);
    }
    return b;
}

}  // namespace tribo::reduced
