#pragma once
// The contact statistics of a DEM run, the data the population balance is driven by: per species
// and partner (the wall or a species), contact events per second of residence and the area change
// dA per event, in bins of time since entry, plus one all-times row per group. Written by
// dem/records (contact_stats.csv, docs/formats.md), read back by reduced/dem_files.h. SI units.
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace tribo::model {

// Width of the time-since-entry bins a run writes [s] (the reader takes the width from the file).
inline constexpr double contact_stats_bin_s = 0.02;

struct ContactStatisticsRow {
    int species = 0;
    int partner = -1;                  // -1: the wall; else a species index
    double t_lo_s = 0.0;               // time since entry, bin start
    double t_hi_s = INFINITY;          // bin end; +inf on the all-times row
    double exposure_particle_s = 0.0;  // particle-seconds spent in the bin by particles that left
    long long events = 0;
    std::optional<double> rate_per_s;  // events / exposure; none without exposure
    // dA per event [m^2]: mean and the 5, 25, 50, 75, 95% quantiles; none without events.
    std::optional<std::array<double, 6>> dA_m2;

    bool all_times() const { return std::isinf(t_hi_s); }
};

struct ContactStatistics {
    std::vector<std::string> species;  // names, in the case's order
    double bin_s = 0.0;                // width of the time-since-entry bins [s]
    std::vector<ContactStatisticsRow> rows;
};

// The file's columns, for writer and reader alike.
inline const std::vector<std::string> contact_stats_columns{
    "species", "partner", "t_since_entry_lo_s", "t_since_entry_hi_s", "exposure_particle_s", "events", "rate_per_s",
    "dA_mean_m2", "dA_p05_m2", "dA_p25_m2", "dA_p50_m2", "dA_p75_m2", "dA_p95_m2"};

}  // namespace tribo::model
