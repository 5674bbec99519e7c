#include "study/campaigns/feed_study.h"
#include "input/dem_case.h"
#include "input/unpublished.h"
#include "study/calibration/area_consistent_kappa_case.h"

#include "dem/charging/charging_setup.h"
#include "input/csv_formats.h"
#include "model/input_error.h"
#include "reduced/dem_statistics.h"
#include "study/core/experiments.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

FeedStudyResult feed_study(const std::string& case_file, const FeedStudyOptions& o) {
    const model::DemCase c = input::load_dem_case(case_file, o.materials);
    if (o.dem_dirs.size() < 2) throw InputError("command line", "--dem", std::to_string(o.dem_dirs.size()) + " folder(s)",
                                                "give DEM runs at two feed rates or more");
    FeedStudyResult r;
    for (const auto& d : o.dem_dirs) r.runs.push_back(reduced::read_feed_run(d, c));
    std::sort(r.runs.begin(), r.runs.end(), [](const auto& a, const auto& b) { return a.feed_rate_per_s < b.feed_rate_per_s; });
    try {
        r.model = reduced::fit_feed_model(r.runs);
    } catch (const std::invalid_argument& e) {
        throw InputError("command line", "--dem", o.dem_dirs.front(), e.what());
    }
    const auto channels = charging::load_channels(with_pp_area_ratios(c, input::case_library(c)));
    {
        std::vector<std::string> names;
        for (const auto& ch : channels) names.push_back(ch.name);
        if (!reduced::are_corners(names))
            throw InputError(c.path, "charging.channels", fmt::format("{}", fmt::join(names, ",")), "the feed study needs min, avg, max");
    }
    const Experiment e = find_experiment(input::load_experiments(o.cases_dir + "/paper/experiments.csv"), c.name);
    r.has_experiment = e.has, r.experiment_C = e.value_C, r.experiment_ci95_C = e.ci95_C;
    r.measured_feed_per_s = c.feed.rate_per_s;

    Table& rt = r.runs_table;
    rt.title = fmt::format("DEM runs of {} at several feed rates", c.name);
    const Format e6 = spec_format("{:.6e}");
    rt.columns = {Column("feed_per_s", "feed [1/s]", Format{}, fixed_format(0)),
                  Column("holdup", "hold-up", e6, fixed_format(2)),
                  Column("residence_mean_s", "residence [s]", e6, fixed_format(4)),
                  Column("wall_rate_per_s", "wall events [1/s]", e6, fixed_format(1)),
                  Column("pair_rate_per_s", "particle events [1/s]", e6, fixed_format(2)),
                  Column("dem_bulk_avg_C", "DEM bulk (avg) [C]", e6, sci_format(4)),
                  Column("", "folder").text_only()};
    for (const auto& run : r.runs) {
        double pair = 0.0;
        for (double x : run.pair_rate_per_s[0]) pair += x;
        const int k_avg = reduced::channel_index(run.channels, "avg");
        const double avg = k_avg >= 0 ? run.dem_bulk_C[k_avg] : std::nan("");
        rt.add({run.feed_rate_per_s, run.holdup, run.residence_mean_s[0], run.wall_rate_per_s[0], pair, avg, run.dir});
    }
    Table& ft = r.fit_table;
    ft.title = "Least-squares lines against the hold-up H (GSL): y = c0 + c1 H, +- standard errors";
    ft.columns = {Column("", "quantity").text_only(), Column("", "species").text_only(), Column("", "c0").text_only(),
                  Column("", "c1 (per particle inside)").text_only()};
    for (std::size_t s = 0; s < c.species.size(); ++s) {
        auto row = [&](const std::string& q, const reduced::LinearFit& f) {
            ft.add({q, c.species[s].name, sci(f.c0, 4) + " +- " + sci(f.se0, 1), sci(f.c1, 4) + " +- " + sci(f.se1, 1)});
        };
        row("residence [s]", r.model.residence_s[s]);
        row("wall events [1/s]", r.model.wall_rate[s]);
        for (std::size_t p = 0; p < c.species.size(); ++p) row("events with " + c.species[p].name + " [1/s]", r.model.pair_rate[s][p]);
    }
    std::vector<double> feeds = o.feeds_per_s;
    for (const auto& run : r.runs) feeds.push_back(run.feed_rate_per_s);
    feeds.push_back(46.0);
    feeds.push_back(107.0);
    std::sort(feeds.begin(), feeds.end());
    feeds.erase(std::unique(feeds.begin(), feeds.end()), feeds.end());

    Table& pt = r.prediction_table;
    pt.title = fmt::format("Population balance: bulk charge of {} at the exit versus feed rate ({} replicates, +- SE)", c.name, o.replicates);
    // Per set (min, avg, max: checked above): "mean +- SE" in text, mean and SE in CSV.
    pt.columns = {Column("feed_per_s", "feed [1/s]", Format{}, fixed_format(0)), Column("holdup", "hold-up", e6, fixed_format(2))};
    for (const char* set : {"min", "avg", "max"})
        pt.columns.insert(pt.columns.end(), {Column("", std::string(set) + " [C]").text_only(),
                                             Column(std::string(set) + "_C", "", e6).csv_only(),
                                             Column(std::string(set) + "_se_C", "", e6).csv_only()});
    pt.columns.push_back(Column("", "experiment [C]").text_only());
    for (double F : feeds) {
        FeedPoint pnt;
        pnt.feed_per_s = F;
        pnt.holdup = reduced::holdup_at_feed(r.model, F);
        if (std::isnan(pnt.holdup)) continue;
        const auto& base = *std::min_element(r.runs.begin(), r.runs.end(), [&](const auto& a, const auto& b) {
            return std::abs(a.holdup - pnt.holdup) < std::abs(b.holdup - pnt.holdup);
        });
        reduced::PredictionOptions po;
        po.replicates = o.replicates;
        po.seed = static_cast<std::uint64_t>(o.seed);
        const auto pred = reduced::predict_sample(reduced::input_at_feed(r.model, base, F), channels, po);
        std::vector<Cell> row{F, pnt.holdup};
        for (const auto& set : pred.sets) {
            pnt.mean_C.push_back(set.bulk_mean_C);
            pnt.se_C.push_back(set.bulk_se_C);
            row.insert(row.end(), {sci(set.bulk_mean_C, 3) + " +- " + sci(set.bulk_se_C, 1), set.bulk_mean_C, set.bulk_se_C});
        }
        row.push_back(e.has && F == c.feed.rate_per_s ? sci(e.value_C, 3) + " +- " + sci(e.ci95_C, 1) : "");
        pt.add(std::move(row));
        r.points.push_back(pnt);
    }
    auto at = [&](double F) {
        for (const auto& p : r.points)
            if (p.feed_per_s == F && p.mean_C.size() == 3) return p;
        return FeedPoint{};
    };
    const FeedPoint p46 = at(46.0), p107 = at(107.0), own = at(c.feed.rate_per_s);
    if (!p46.mean_C.empty() && !p107.mean_C.empty()) {
        const double change = p46.mean_C[1] / p107.mean_C[1] - 1.0;
        pt.notes.push_back(fmt::format(
            "At 107 particles/s the surrogate predicts {} C (avg set; min-max {} to {} C); at 46 particles/s, {} C ({} to {} "
            "C): a change of {:+.1f}% (avg) while the hold-up goes from {:.1f} to {:.1f} particles. The case's feed is {}/s; "
            "the experiment: {} C{}.",
            sci(p107.mean_C[1], 3), sci(p107.mean_C[0], 3), sci(p107.mean_C[2], 3), sci(p46.mean_C[1], 3), sci(p46.mean_C[0], 3),
            sci(p46.mean_C[2], 3), 100.0 * change, p107.holdup, p46.holdup, fixed(c.feed.rate_per_s, 0),
            e.has ? sci(e.value_C, 3) : std::string("not published"),
            e.has && !own.mean_C.empty() ? fmt::format(", {:.2f} x the prediction at that feed", e.value_C / own.mean_C[1]) : ""));
        const double wall_change = r.model.wall_rate[0].at(p107.holdup) / r.model.wall_rate[0].at(p46.holdup) - 1.0;
        pt.notes.push_back(fmt::format(
            "Particle-particle events only share charge within a species (Gamma_PP = 0), so a single species' bulk charge "
            "follows its wall events per particle: the fitted wall rate changes by {:+.1f}% between these hold-ups.",
            100.0 * wall_change));
    }
    return r;
}

}  // namespace tribo::study
