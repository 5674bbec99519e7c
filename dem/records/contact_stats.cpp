#include "dem/records/contact_stats.h"

#include "io/table.h"

#include <fmt/format.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace tribo::records {

namespace {
// The dA of every event of the particles that left, per (species, partner) and per bin of time
// since entry (index `bins`: all times); partner 0 = wall, 1 + s = species s.
struct EventSamples {
    std::vector<double> residence, entry;  // per particle id; residence < 0: still inside
    std::vector<int> species;
    int bins = 1;
    std::map<std::pair<int, int>, std::vector<std::vector<double>>> dA;
};

EventSamples collect(const run::RunResult& run, const std::vector<engine::ContactEventRecord>& events, double bin_s) {
    EventSamples es;
    es.residence.assign(run.particles.size(), -1.0);
    es.entry.assign(run.particles.size(), 0.0);
    es.species.assign(run.particles.size(), 0);
    double longest = 0.0;
    for (const auto& p : run.particles) {
        if (p.id < 0 || p.id >= static_cast<int>(es.residence.size())) continue;
        es.species[p.id] = p.species;
        es.entry[p.id] = p.t_insert;
        if (p.t_exit >= 0.0) es.residence[p.id] = p.t_exit - p.t_insert, longest = std::max(longest, p.t_exit - p.t_insert);
    }
    es.bins = std::max(1, static_cast<int>(std::ceil(longest / bin_s)));
    auto add = [&](int id, int partner, double t_start, double area) {
        if (id < 0 || id >= static_cast<int>(es.residence.size()) || es.residence[id] < 0.0) return;
        auto& v = es.dA[{es.species[id], partner}];
        if (v.empty()) v.resize(es.bins + 1);
        const int b = std::min(es.bins - 1, static_cast<int>((t_start - es.entry[id]) / bin_s));
        v[std::max(0, b)].push_back(area);
        v[es.bins].push_back(area);  // all times
    };
    for (const auto& e : events) {
        if (e.wall) {
            add(e.particle_i, 0, e.t_start_s, e.area_sum_m2);
        } else {
            add(e.particle_i, 1 + e.species_j, e.t_start_s, e.area_sum_m2);
            add(e.particle_j, 1 + e.species_i, e.t_start_s, e.area_sum_m2);
        }
    }
    return es;
}

const io::Format e6 = io::spec_format("{:.6e}");
}  // namespace

model::ContactStatistics contact_statistics(const run::RunResult& run, const std::vector<engine::ContactEventRecord>& events,
                                           const std::vector<std::string>& names, double bin_s) {
    const int ns = static_cast<int>(names.size());
    const int np = ns + 1;
    EventSamples es = collect(run, events, bin_s);
    const int bins = es.bins;
    const auto& residence = es.residence;
    const auto& species = es.species;
    auto& dA = es.dA;
    // Exposure: particle-seconds spent at each time since entry, per species.
    std::vector<std::vector<double>> exposure(ns, std::vector<double>(bins + 1, 0.0));
    for (std::size_t id = 0; id < residence.size(); ++id) {
        if (residence[id] < 0.0) continue;
        for (int b = 0; b < bins; ++b) exposure[species[id]][b] += std::max(0.0, std::min((b + 1) * bin_s, residence[id]) - b * bin_s);
        exposure[species[id]][bins] += residence[id];
    }
    model::ContactStatistics stats;
    stats.species = names;
    stats.bin_s = bin_s;
    for (int sp = 0; sp < ns; ++sp)
        for (int partner = 0; partner < np; ++partner) {
            auto it = dA.find({sp, partner});
            std::vector<std::vector<double>> none(bins + 1);
            auto& samples = it == dA.end() ? none : it->second;
            for (int b = 0; b <= bins; ++b) {
                std::vector<double>& v = samples[b];
                std::sort(v.begin(), v.end());
                model::ContactStatisticsRow row;
                row.species = sp;
                row.partner = partner - 1;
                row.t_lo_s = b < bins ? b * bin_s : 0.0;
                row.t_hi_s = b < bins ? (b + 1) * bin_s : INFINITY;
                row.exposure_particle_s = exposure[sp][b];
                row.events = static_cast<long long>(v.size());
                if (row.exposure_particle_s > 0) row.rate_per_s = v.size() / row.exposure_particle_s;
                if (!v.empty()) {
                    auto q = [&](double f) { return gsl_stats_quantile_from_sorted_data(v.data(), 1, v.size(), f); };
                    row.dA_m2 = std::array<double, 6>{gsl_stats_mean(v.data(), 1, v.size()), q(0.05), q(0.25), q(0.5), q(0.75), q(0.95)};
                }
                stats.rows.push_back(row);
            }
        }
    return stats;
}

std::string contact_stats_csv(const model::ContactStatistics& stats) {
    io::Table t;
    t.comment = "contact statistics per species and partner: events per second of residence and dA per event,\n"
                "in bins of time since entry (last row of each group: all times, t_hi_s = inf); SI units";
    const std::vector<io::Format> formats{{}, {}, io::spec_format("{:.4f}"), io::spec_format("{:.4f}"), e6, {}, e6};
    for (std::size_t i = 0; i < model::contact_stats_columns.size(); ++i)
        t.columns.push_back(io::csv_column(model::contact_stats_columns[i], i < formats.size() ? formats[i] : e6));
    for (const model::ContactStatisticsRow& r : stats.rows) {
        std::vector<io::Cell> cells{stats.species[r.species], r.partner < 0 ? "wall" : stats.species[r.partner], r.t_lo_s,
                                    r.all_times() ? io::Cell("inf") : io::Cell(r.t_hi_s), r.exposure_particle_s, r.events,
                                    r.rate_per_s ? io::Cell(*r.rate_per_s) : io::Cell()};
        for (std::size_t q = 0; q < 6; ++q)
            if (r.dA_m2) cells.emplace_back((*r.dA_m2)[q]);
            else cells.emplace_back();
        t.add(std::move(cells));
    }
    return t.csv_rows().str();
}

}  // namespace tribo::records

namespace tribo::records {

std::string dA_distribution_csv(const run::RunResult& run, const std::vector<engine::ContactEventRecord>& events,
                                const std::vector<std::string>& names, int levels) {
    EventSamples es = collect(run, events, 1.0);
    io::Table t;
    t.comment = fmt::format("dA per contact event over all times, per species and partner (particles that left), as the\n"
                            "quantile function at {} evenly spaced levels (GSL quantiles of the sorted sample); SI units",
                            levels);
    t.columns = {io::csv_column("species"), io::csv_column("partner"), io::csv_column("events"),
                 io::csv_column("level", io::spec_format("{:.2f}")), io::csv_column("dA_m2", e6)};
    for (auto& [key, samples] : es.dA) {
        std::vector<double>& v = samples[es.bins];
        if (v.empty()) continue;
        std::sort(v.begin(), v.end());
        const std::string partner = key.second == 0 ? "wall" : names[key.second - 1];
        for (int k = 0; k < levels; ++k) {
            const double level = double(k) / (levels - 1);
            t.add({names[key.first], partner, v.size(), level, gsl_stats_quantile_from_sorted_data(v.data(), 1, v.size(), level)});
        }
    }
    return t.csv_rows().str();
}

}  // namespace tribo::records
