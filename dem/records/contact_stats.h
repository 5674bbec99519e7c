#pragma once
// Contact statistics for the reduced model: per species and per partner (the wall, or a
// species), the contact events per second of residence and the distribution of the area change
// dA per event, in bins of time since entry, plus an all-times row. Built from the run's event
// records and per-particle residence times. Format: docs/formats.md (contact_stats.csv).
#include "dem/engine/contact_event.h"
#include "dem/run/charger_run.h"
#include "model/contact_statistics.h"

#include <string>
#include <vector>

namespace tribo::records {

// Keeps every contact-event record in memory (a run has thousands, not millions).
class EventCollector : public engine::EngineObserver {
public:
    void on_contact_end(const engine::ContactEventRecord& r) override { events.push_back(r); }
    std::vector<engine::ContactEventRecord> events;
};

// The statistics of the particles that left; bin_s: width of the time-since-entry bins [s].
model::ContactStatistics contact_statistics(const run::RunResult& run, const std::vector<engine::ContactEventRecord>& events,
                                           const std::vector<std::string>& species_names,
                                           double bin_s = model::contact_stats_bin_s);
// contact_stats.csv (docs/formats.md).
std::string contact_stats_csv(const model::ContactStatistics& stats);

// The distribution of dA per event over all times, per species and partner, as its quantile
// function at `levels` evenly spaced levels (dA_distribution.csv; the reduced model draws from it).
std::string dA_distribution_csv(const run::RunResult& run, const std::vector<engine::ContactEventRecord>& events,
                                const std::vector<std::string>& species_names, int levels = 101);

}  // namespace tribo::records
