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


// One `tribo dem-results`: its stages in order into the staged folder, and what a signal keeps.
// After a signal: the finished stages and the finished runs of the stage under way are kept
// under OUT.interrupted (compact, as in a complete folder; the runs cut short are dropped),
// and nothing more is written into the staging folder once it has been moved there.
class DemResultsStages {
public:
    DemResultsStages(StagedDirectory& dir, const Context& ctx, const DemResultsOptions& o, const std::atomic<bool>* stop)
        : dir_(dir), ctx_(ctx), o_(o), stop_(stop), root_(dir.file("")), raw_(root_ / "raw") {
        fs::create_directories(raw_);
        if (!o.inputs_file.empty())
            overlay_ = std::make_unique<input::InputOverlay>(
                input::load_input_overlay(o.inputs_file, input::load_declared_inputs(ctx.cases_dir + "/unpublished.toml")));
        values_ = overlay_ ? overlay_->values : std::map<std::string, double>{};
        if (overlay_) dir.write("calibrated_inputs.toml", read_whole_file(o.inputs_file));
    }

    // Every stage, then the README and run.toml; the folder is committed by the caller.
    void run() {
        // A signal that ends a stage from inside (a run's loading of its input files throws
        // Interrupted) stops as one seen between stages: the finished runs of the stage are kept.
        try {
            const std::vector<SampleResult> samples = samples_stage();
            if (overlay_ && !overlay_->ci95_low.empty()) honest_interval_stage(samples);
            bare_tube_stage(samples);
            sweep_stage();
            feed_stage();
            finish();
        } catch (const Interrupted&) {
            if (moved_) throw;
            if (!stage_runs_.empty() && fs::is_directory(stage_runs_)) keep_finished(stage_runs_, stage_kept_);
            stop_now(stage_);
        }
    }

private:
    std::string provenance(bool interrupted) const {
        return input::TomlLines()
                   .comment("provenance: each run folder holds its resolved case (with the seed) and run.toml")
                   .add("program", "tribo")
                   .add("version", program_version())
                   .add("command_line", ctx_.command_line)
                   .add("near_field", o_.near_field)
                   .str() +
               fmt::format("feeds_per_s = [{}]\n", fmt::join(o_.feeds_per_s, ", ")) +
               (interrupted ? "interrupted = true\n" : "");
    }

    [[noreturn]] void stop_now(const std::string& stage) {
        std::error_code ec;
        fs::remove_all(raw_, ec);
        dir_.write("README.md", "# Interrupted DEM results (not read by `tribo paper`)\n\nStopped by a signal during " + stage +
                                    ". The stages before it are complete; of " + stage +
                                    " only the runs that finished are here. `" + ctx_.command_line +
                                    "` starts again from the beginning.\n");
        dir_.write("run.toml", provenance(true));
        moved_ = true;  // the staging folder is under OUT.interrupted: nothing more goes into it
        const fs::path kept = dir_.commit_interrupted();
        throw Interrupted(fmt::format("interrupted during {}: the finished runs are in {} ({} was not touched); a rerun "
                                      "starts from the beginning",
                                      stage, kept.string(), dir_.final_path().string()));
    }

    void stop_if_asked(const std::string& stage) {
        if (stop_ && stop_->load()) stop_now(stage);
    }

    // Every sample (tribo dem --all) and samples/comparison.{csv,txt}.
    std::vector<SampleResult> samples_stage() {
        if (!o_.quiet) std::cerr << "dem-results: every sample (tribo dem --all)\n";
        AllOptions ao;
        ao.overlay = overlay_.get();
        ao.near_field = o_.near_field;
        ao.out = (raw_ / "samples").string();
        ao.jobs = o_.jobs;
        ao.quiet = o_.quiet;
        ao.command_line = ctx_.command_line;
        fs::create_directories(ao.out);
        std::vector<SampleResult> samples = run_all_samples(ctx_.cases_dir, ao, stop_);
        keep_finished(raw_ / "samples", root_ / "samples");
        stop_if_asked("the samples (tribo dem --all)");
        const Table t = comparison_table(samples);
        dir_.write("samples/comparison.csv", t.csv_rows().str());
        dir_.write("samples/comparison.txt", print(t));
        return samples;
    }

    // The calibrated inputs at their 95% CI ends (samples/comparison_honest.{csv,txt}).
    void honest_interval_stage(const std::vector<SampleResult>& samples) {
        if (!o_.quiet) std::cerr << "dem-results: the honest interval (calibrated inputs at their 95% CI ends)\n";
        stage_ = "the honest interval";
        stage_runs_.clear();
        const auto ranges = ci_widened_ranges(samples, *overlay_, o_.jobs, o_.quiet, stop_);
        stop_if_asked("the honest interval");
        const Table h = ci_widened_table(ranges);
        dir_.write("samples/comparison_honest.csv", h.csv_rows().str());
        dir_.write("samples/comparison_honest.txt", print(h));
    }

    void bare_tube_stage(const std::vector<SampleResult>& samples) {
        if (!o_.quiet) std::cerr << "dem-results: the bare tube with the inlet's lateral spread (its declared range)\n";
        fs::create_directories(raw_ / "bare-tube");
        stage_ = "the bare tube";
        stage_runs_ = raw_ / "bare-tube";
        stage_kept_ = root_ / "bare-tube";
        const auto bare = run_bare_tube(samples, (raw_ / "bare-tube").string(), o_.jobs, o_.quiet, stop_);
        keep_finished(raw_ / "bare-tube", root_ / "bare-tube");
        stop_if_asked("the bare tube");
        const Table bt = bare_tube_table(bare);
        dir_.write("bare-tube/bare_tube.csv", bt.csv_rows().str());
        dir_.write("bare-tube/bare_tube.txt", print(bt));
    }

    void sweep_stage() {
        if (!o_.quiet) std::cerr << "dem-results: the pitch sweep (tribo sweep)\n";
        model::DemCase base = sweep_base_case(ctx_.cases_dir + "/sweep/ptfe-3.18.toml", values_, "tribo dem-results",
                                              ctx_.cases_dir + "/fits/sweep-feed.toml");
        if (!o_.near_field) base.charging.near_field = false;
        SweepSettings s;
        s.jobs = o_.jobs;
        s.quiet = o_.quiet;
        s.command_line = ctx_.command_line;
        s.out = (raw_ / "sweep").string();  // the run folders, so that an interrupted sweep keeps its finished runs
        stage_ = "the pitch sweep";
        stage_runs_ = raw_ / "sweep" / "runs";
        stage_kept_ = root_ / "sweep" / "runs";
        const auto sweep = run_sweep(base, s, stop_);
        fs::create_directories(root_ / "sweep");
        if (stop_ && stop_->load()) {
            keep_finished(raw_ / "sweep" / "runs", root_ / "sweep" / "runs");
            stop_if_asked("the pitch sweep");
        }
        dir_.write("sweep/sweep.txt", sweep_report(sweep));
        dir_.write("sweep/sweep.csv", sweep_csv(sweep));
        dir_.write("sweep/welch.csv", welch_csv(sweep));
        dir_.write("sweep/sweep_outcomes.txt", sweep_outcomes_report(sweep));
        dir_.write("sweep/sweep_outcomes.csv", sweep_outcomes_csv(sweep));
        dir_.write("sweep/case.toml", input::resolved_toml(base));
        dir_.write("sweep/run.toml", sweep_provenance(ctx_, base.seed, s.replicates));
    }

    // 0.794 mm PTFE at each feed rate (tribo dem --feed-rate), the runs in parallel.
    void feed_stage() {
        if (!o_.quiet) std::cerr << "dem-results: 0.794 mm PTFE at several feed rates (tribo dem --feed-rate)\n";
        stage_ = "the feed-rate runs";
        stage_runs_.clear();
        parallel_for(o_.feeds_per_s.size(), o_.jobs, [&](std::size_t k) {
            std::map<std::string, double> at = values_;
            at["feed_rate"] = o_.feeds_per_s[k];  // the feed study's own feed, recorded as the run's input
            model::DemCase c = case_at(ctx_.cases_dir + "/samples/ssss-ptfe-0.794.toml", at, "tribo dem-results feed run");
            if (!o_.near_field) c.charging.near_field = false;
            const std::string name = fmt::format("ptfe-0.794-feed-{}", o_.feeds_per_s[k]);
            DemJobOptions jo;
            jo.out = (raw_ / "feed" / name).string();
            jo.quiet = true;
            jo.command_line = ctx_.command_line + fmt::format(" (feed run {})", o_.feeds_per_s[k]);
            jo.stop = stop_;
            fs::create_directories(raw_ / "feed");
            if (!run_dem_job(c, jo).run.interrupted) keep_compact(jo.out, root_ / "feed" / name);
        }, stop_);
        stop_if_asked("the feed-rate runs");
    }

    // The raw folders go; the README and run.toml of a complete folder.
    void finish() {
        fs::remove_all(raw_);
        dir_.write("README.md",
                   "# DEM results read by `tribo paper`\n\n"
                   "Made by our own DEM with `" + ctx_.command_line + "` (equivalently: `tribo dem --all`, `tribo sweep`, and `tribo dem "
                   "cases/samples/ssss-ptfe-0.794.toml --feed-rate F` for F in the feed/ folder names). Each run folder holds its "
                   "resolved case (`case.toml`, with the seed) and `run.toml`. Formats: docs/formats.md. The raw event logs are "
                   "left out; rerun a case with `tribo dem CASE --out DIR` to get them.\n");
        dir_.write("run.toml", provenance(false));
        stage_ = "the last writes";
        stop_if_asked(stage_);
    }

    StagedDirectory& dir_;
    const Context& ctx_;
    const DemResultsOptions& o_;
    const std::atomic<bool>* stop_;
    const fs::path root_;
    const fs::path raw_;  // full result folders, removed before the commit
    std::unique_ptr<input::InputOverlay> overlay_;
    std::map<std::string, double> values_;
    bool moved_ = false;
    std::string stage_ = "the samples (tribo dem --all)";  // the stage under way, and where its runs go
    fs::path stage_runs_ = raw_ / "samples", stage_kept_ = root_ / "samples";
};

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
    DemResultsStages(dir, ctx, o, stop).run();
    dir.commit();
}

}  // namespace tribo::study
