#include "bench/bench_reduced.h"

#include "dem/charging/charging_setup.h"
#include "input/csv_table.h"
#include "input/dem_case.h"
#include "io/table.h"
#include "model/dem_result_files.h"
#include "model/input_error.h"
#include "reduced/dem_statistics.h"
#include "reduced/sample_prediction.h"
#include "study/core/samples.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

namespace tribo::bench {

using namespace tribo::study;
using namespace tribo::io;

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Sample {
    std::string name;
    reduced::PopulationInput input;
    std::vector<model::ChargeChannel> channels;
    double dem_wall_s = 0.0;
    long events = 0;
    double surrogate_s = 0.0;
};
}  // namespace

void run_bench_reduced(const study::Context& ctx, const BenchReducedOptions& o) {
    const std::string dem = o.dem_dir.empty() ? ctx.cases_dir + "/dem-results/samples" : o.dem_dir;
    const std::vector<std::string> files = sample_case_files(ctx.cases_dir);
    const auto t_read = Clock::now();
    std::vector<Sample> samples;
    for (const auto& f : files) {
        const model::DemCase c = input::load_dem_case(f);
        const std::string dir = dem + "/" + sample_folder_name(c);
        Sample s;
        s.name = c.name;
        s.input = reduced::read_dem_statistics(dir, c);
        s.channels = charging::load_channels(c);
        const input::CsvTable summary = input::CsvTable::load(dir + "/" + std::string(model::summary_file));
        for (std::size_t k = 0; k < summary.rows(); ++k)
            if (summary.text(k, "key") == "wall_time_s") s.dem_wall_s = summary.number(k, "value");
        samples.push_back(std::move(s));
    }
    const double read_s = seconds_since(t_read);
    reduced::PredictionOptions po;
    po.replicates = 1;
    // The bulk charge per set is the prediction timed here; the per-species exit quantiles
    // are timed separately below.
    po.exit_distribution = false;
    std::vector<double> totals, with_quantiles;
    for (int rep = 0; rep < o.repeats; ++rep) {
        reduced::PredictionOptions pq = po;
        pq.exit_distribution = true;
        const auto tq = Clock::now();
        for (auto& s : samples) (void)reduced::predict_sample(s.input, s.channels, pq);
        with_quantiles.push_back(seconds_since(tq));
        const auto t0 = Clock::now();
        for (auto& s : samples) {
            const auto ts = Clock::now();
            po.seed = static_cast<std::uint64_t>(rep + 1);
            const auto p = reduced::predict_sample(s.input, s.channels, po);
            const double dt = seconds_since(ts);
            s.surrogate_s = rep == 0 ? dt : std::min(s.surrogate_s, dt);
            s.events = p.wall_events + p.pair_events;
        }
        totals.push_back(seconds_since(t0));
    }
    std::sort(totals.begin(), totals.end());
    std::sort(with_quantiles.begin(), with_quantiles.end());
    const double total = totals[totals.size() / 2], total_q = with_quantiles[with_quantiles.size() / 2];
    Table t;
    t.title = fmt::format("Population balance, one replicate of the min/avg/max sets per sample, one thread "
                          "(fastest of {} repetitions per sample), against the DEM's recorded wall time",
                          o.repeats);
    t.columns = {Column("", "sample").text_only(), Column("", "events").text_only(),
                 Column("", "surrogate [ms]", Format{}, fixed_format(3)).text_only().scaled_in_text(1e3),
                 Column("", "DEM [s]", Format{}, fixed_format(1)).text_only(),
                 Column("", "DEM / surrogate", Format{}, spec_format("{:.3g}")).text_only()};
    double dem_total = 0.0, worst = 1e300;
    long events = 0;
    for (const auto& s : samples) {
        const double ratio = s.dem_wall_s / s.surrogate_s;
        worst = std::min(worst, ratio);
        dem_total += s.dem_wall_s;
        events += s.events;
        t.add({s.name, s.events, s.surrogate_s, s.dem_wall_s, ratio});
    }
    t.notes.push_back(fmt::format("All {} samples x 3 sets, bulk charge: {:.4f} s (median of {} repetitions; {:.3g} "
                                  "events/s); with the per-species exit-charge quantiles: {:.4f} s; reading the "
                                  "statistics files: {:.4f} s. DEM for the same samples: {:.1f} s. Ratio of the totals "
                                  "{:.3g}; smallest per-sample ratio {:.3g}. DEM results from {}.",
                                  samples.size(), total, o.repeats, events / total, total_q, read_s, dem_total,
                                  dem_total / total, worst, dem));
    std::cout << print(t);
}

}  // namespace tribo::bench
