#include "study/campaigns/dem_results.h"
#include "input/dem_case.h"
#include "model/dem_result_files.h"

#include "input/toml_lines.h"

#include "io/interrupt.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "model/input_error.h"
#include "study/campaigns/bare_tube.h"
#include "study/campaigns/ci_widened_range.h"
#include "study/campaigns/dem_all.h"
#include "study/campaigns/sweep.h"
#include "study/core/parallel.h"
#include "study/job/dem_job.h"
#include "study/job/input_runs.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

namespace fs = std::filesystem;

namespace {
const std::vector<std::string> kKept = {std::string(model::particles_file), std::string(model::contact_stats_file),
                                        std::string(model::dA_distribution_file), std::string(model::summary_file),
                                        "charge.txt", "case.toml", "run.toml"};

void keep_compact(const fs::path& from, const fs::path& to) {
    fs::create_directories(to);
    for (const auto& f : kKept) {
        if (!fs::exists(from / f)) {
            if (f == "charge.txt") continue;  // only runs with a [charging] section write it
            throw InputError((from / f).string(), "dem results", f, "the DEM run did not write it");
        }
        fs::copy_file(from / f, to / f, fs::copy_options::overwrite_existing);
    }
}

// A run folder of a stage that finished: a run cut short by a signal was put under
// NAME.interrupted (its records are partial) and is not kept.
bool finished_run(const fs::directory_entry& d) {
    const std::string name = d.path().filename().string();
    return d.is_directory() && name.find(".interrupted") == std::string::npos && name.find(".partial-") == std::string::npos;
}

// The compact copy of every finished run folder under `from` into `to`; how many.
int keep_finished(const fs::path& from, const fs::path& to) {
    int kept = 0;
    std::error_code ec;
    if (!fs::is_directory(from, ec)) return 0;
    for (const auto& d : fs::directory_iterator(from))
        if (finished_run(d)) keep_compact(d.path(), to / d.path().filename()), ++kept;
    return kept;
}
}  // namespace

std::vector<std::string> feed_run_dirs(const std::string& results_dir) {
    std::vector<std::pair<double, std::string>> runs;
    const fs::path feed = fs::path(results_dir) / "feed";
    if (!fs::is_directory(feed)) throw InputError(feed.string(), "feed", "", "no feed-rate runs (tribo paper --fresh makes them)");
    for (const auto& d : fs::directory_iterator(feed)) {
        const std::string name = d.path().filename().string();
        const auto at = name.rfind("-feed-");
        if (!d.is_directory() || at == std::string::npos) continue;
        char* end = nullptr;
        const std::string number = name.substr(at + 6);
        const double feed = std::strtod(number.c_str(), &end);
        if (number.empty() || *end != '\0' || !(feed > 0.0))
            throw InputError(d.path().string(), "feed folder", name, "expected ...-feed-<particles per second>");
        runs.push_back({feed, d.path().string()});
    }
    std::sort(runs.begin(), runs.end());
    std::vector<std::string> dirs;
    for (const auto& r : runs) dirs.push_back(r.second);
    return dirs;
}

void produce_dem_results(const Context& ctx, const DemResultsOptions& o, const std::atomic<bool>* stop) {
    StagedDirectory dir(o.out, replace_policy(ctx));
    const fs::path root = dir.file("");
    const fs::path raw = root / "raw";  // full result folders, removed before the commit
    fs::create_directories(raw);

    std::unique_ptr<input::InputOverlay> overlay;
    if (!o.inputs_file.empty())
        overlay = std::make_unique<input::InputOverlay>(
            input::load_input_overlay(o.inputs_file, input::load_declared_inputs(ctx.cases_dir + "/unpublished.toml")));
    const std::map<std::string, double> values = overlay ? overlay->values : std::map<std::string, double>{};
    if (overlay) dir.write("calibrated_inputs.toml", read_whole_file(o.inputs_file));
    const auto provenance = [&](bool interrupted) {
        return input::TomlLines()
                   .comment("provenance: each run folder holds its resolved case (with the seed) and run.toml")
                   .add("program", "tribo")
                   .add("version", program_version())
                   .add("command_line", ctx.command_line)
                   .add("near_field", o.near_field)
                   .str() +
               fmt::format("feeds_per_s = [{}]\n", fmt::join(o.feeds_per_s, ", ")) +
               (interrupted ? "interrupted = true\n" : "");
    };
    // After a signal: the finished stages and the finished runs of the stage under way are kept
    // under OUT.interrupted (compact, as in a complete folder; the runs cut short are dropped),
    // and nothing more is written into the staging folder once it has been moved there.
    bool moved = false;  // the staging folder is under OUT.interrupted: nothing more goes into it
    const auto stop_now = [&](const std::string& stage) {
        std::error_code ec;
        fs::remove_all(raw, ec);
        dir.write("README.md", "# Interrupted DEM results (not read by `tribo paper`)\n\nStopped by a signal during " + stage +
                                   ". The stages before it are complete; of " + stage +
                                   " only the runs that finished are here. `" + ctx.command_line +
                                   "` starts again from the beginning.\n");
        dir.write("run.toml", provenance(true));
        moved = true;
        const fs::path kept = dir.commit_interrupted();
        throw Interrupted(fmt::format("interrupted during {}: the finished runs are in {} ({} was not touched); a rerun "
                                      "starts from the beginning",
                                      stage, kept.string(), dir.final_path().string()));
    };
    const auto stop_if_asked = [&](const std::string& stage) {
        if (stop && stop->load()) stop_now(stage);
    };
    // A signal that ends a stage from inside (a run's loading of its input files throws
    // Interrupted) stops as one seen between stages: the finished runs of the stage are kept.
    std::string stage = "the samples (tribo dem --all)";
    fs::path stage_runs = raw / "samples", stage_kept = root / "samples";
    try {

        if (!o.quiet) std::cerr << "dem-results: every sample (tribo dem --all)\n";
        AllOptions ao;
        ao.overlay = overlay.get();
        ao.near_field = o.near_field;
        ao.out = (raw / "samples").string();
        ao.jobs = o.jobs;
        ao.quiet = o.quiet;
        ao.command_line = ctx.command_line;
        fs::create_directories(ao.out);
        const auto samples = run_all_samples(ctx.cases_dir, ao, stop);
        keep_finished(raw / "samples", root / "samples");
        stop_if_asked("the samples (tribo dem --all)");
        const Table t = comparison_table(samples);
        dir.write("samples/comparison.csv", t.csv_rows().str());
        dir.write("samples/comparison.txt", print(t));
        if (overlay && !overlay->ci95_low.empty()) {
            if (!o.quiet) std::cerr << "dem-results: the honest interval (calibrated inputs at their 95% CI ends)\n";
            stage = "the honest interval";
            stage_runs.clear();
            const auto ranges = ci_widened_ranges(samples, *overlay, o.jobs, o.quiet, stop);
            stop_if_asked("the honest interval");
            const Table h = ci_widened_table(ranges);
            dir.write("samples/comparison_honest.csv", h.csv_rows().str());
            dir.write("samples/comparison_honest.txt", print(h));
        }

        if (!o.quiet) std::cerr << "dem-results: the bare tube with the inlet's lateral spread (its declared range)\n";
        fs::create_directories(raw / "bare-tube");
        stage = "the bare tube";
        stage_runs = raw / "bare-tube";
        stage_kept = root / "bare-tube";
        const auto bare = run_bare_tube(samples, (raw / "bare-tube").string(), o.jobs, o.quiet, stop);
        keep_finished(raw / "bare-tube", root / "bare-tube");
        stop_if_asked("the bare tube");
        const Table bt = bare_tube_table(bare);
        dir.write("bare-tube/bare_tube.csv", bt.csv_rows().str());
        dir.write("bare-tube/bare_tube.txt", print(bt));

        if (!o.quiet) std::cerr << "dem-results: the pitch sweep (tribo sweep)\n";
        model::DemCase base = sweep_base_case(ctx.cases_dir + "/sweep/ptfe-3.18.toml", values, "tribo dem-results",
                                              ctx.cases_dir + "/fits/sweep-feed.toml");
        if (!o.near_field) base.charging.near_field = false;
        SweepSettings s;
        s.jobs = o.jobs;
        s.quiet = o.quiet;
        s.command_line = ctx.command_line;
        s.out = (raw / "sweep").string();  // the run folders, so that an interrupted sweep keeps its finished runs
        stage = "the pitch sweep";
        stage_runs = raw / "sweep" / "runs";
        stage_kept = root / "sweep" / "runs";
        const auto sweep = run_sweep(base, s, stop);
        fs::create_directories(root / "sweep");
        if (stop && stop->load()) {
            keep_finished(raw / "sweep" / "runs", root / "sweep" / "runs");
            stop_if_asked("the pitch sweep");
        }
        dir.write("sweep/sweep.txt", sweep_report(sweep));
        dir.write("sweep/sweep.csv", sweep_csv(sweep));
        dir.write("sweep/welch.csv", welch_csv(sweep));
        dir.write("sweep/case.toml", input::resolved_toml(base));
        dir.write("sweep/run.toml", sweep_provenance(ctx, base.seed, s.replicates));

        if (!o.quiet) std::cerr << "dem-results: 0.794 mm PTFE at several feed rates (tribo dem --feed-rate)\n";
        stage = "the feed-rate runs";
        stage_runs.clear();
        parallel_for(o.feeds_per_s.size(), o.jobs, [&](std::size_t k) {
            std::map<std::string, double> at = values;
            at["feed_rate"] = o.feeds_per_s[k];  // the feed study's own feed, recorded as the run's input
            model::DemCase c = case_at(ctx.cases_dir + "/samples/ssss-ptfe-0.794.toml", at, "tribo dem-results feed run");
            if (!o.near_field) c.charging.near_field = false;
            const std::string name = fmt::format("ptfe-0.794-feed-{}", o.feeds_per_s[k]);
            DemJobOptions jo;
            jo.out = (raw / "feed" / name).string();
            jo.quiet = true;
            jo.command_line = ctx.command_line + fmt::format(" (feed run {})", o.feeds_per_s[k]);
            jo.stop = stop;
            fs::create_directories(raw / "feed");
            if (!run_dem_job(c, jo).run.interrupted) keep_compact(jo.out, root / "feed" / name);
        }, stop);
        stop_if_asked("the feed-rate runs");
        fs::remove_all(raw);
        dir.write("README.md",
                  "# DEM results read by `tribo paper`\n\n"
                  "Made by our own DEM with `" + ctx.command_line + "` (equivalently: `tribo dem --all`, `tribo sweep`, and `tribo dem "
                  "cases/samples/ssss-ptfe-0.794.toml --feed-rate F` for F in the feed/ folder names). Each run folder holds its "
                  "resolved case (`case.toml`, with the seed) and `run.toml`. Formats: docs/formats.md. The raw event logs are "
                  "left out; rerun a case with `tribo dem CASE --out DIR` to get them.\n");
        dir.write("run.toml", provenance(false));
        stage = "the last writes";
        stop_if_asked(stage);
    } catch (const Interrupted&) {
        if (moved) throw;
        if (!stage_runs.empty() && fs::is_directory(stage_runs)) keep_finished(stage_runs, stage_kept);
        stop_now(stage);
    }
    dir.commit();
}

}  // namespace tribo::study
