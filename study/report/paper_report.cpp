#include "study/report/paper_report.h"
#include "input/dem_case.h"
#include "model/dem_result_files.h"
#include "study/core/agreement.h"
#include "study/core/paper_agreement.h"
#include "study/core/samples.h"
#include "study/report/paper_crosscheck.h"
#include "study/report/paper_design.h"

#include "input/toml_lines.h"
#include "io/interrupt.h"

#include "dem/charging/transfer.h"
#include "input/csv_table.h"
#include "input/material_library.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "model/input_error.h"
#include "study/calibration/calibrate_tables.h"
#include "study/campaigns/dem_results.h"
#include "study/campaigns/feed_study.h"
#include "study/campaigns/reduced_all.h"
#include "study/report/dem_comparison.h"
#include "study/report/paper_figures.h"
#include "study/report/paper_unpublished.h"
#include "study/report/paper_verification.h"
#include "study/report/report_figure.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

namespace fs = std::filesystem;

namespace {
std::string tables_markdown(const std::vector<const Table*>& tables) {
    std::string s;
    for (const Table* t : tables) s += markdown(*t);
    return s;
}

void write_csv(const StagedDirectory& dir, const std::string& name, const Table& t) {
    CsvRows c = t.csv_rows();
    c.comment = t.title + "; SI units";
    dir.write(name, c.str());
}

std::string class_of(const std::string& id) { return id.substr(0, 4); }
std::array<double, 3> to_array(const double (&v)[3]) { return {v[0], v[1], v[2]}; }

// The DEM results the report reads: the given or shipped folder, or with --fresh every DEM run
// made anew into dir/dem-results (the costly step, so it comes first).
std::string dem_results_folder(const StagedDirectory& dir, const PaperOptions& o, const Context& ctx,
                               const PaperProgress& progress, const std::atomic<bool>* stop) {
    std::string results = o.dem_results.empty() ? ctx.cases_dir + "/dem-results" : o.dem_results;
    if (o.fresh) {
        progress("DEM: every sample, the sweep and the feed-rate runs (--fresh; minutes)");
        DemResultsOptions dro;
        dro.out = dir.file("dem-results").string();
        dro.jobs = o.jobs;
        dro.quiet = o.quiet;
        produce_dem_results(ctx, dro, stop);
        results = dro.out;
    }
    return results;
}

// Every input is checked before any work, so a missing file is reported at once.
void check_dem_results(const Context& ctx, const std::string& results) {
    std::vector<std::string> needed = {"samples/comparison.csv", "sweep/sweep.csv", "sweep/welch.csv", "sweep/sweep.txt"};
    for (const std::string& f : sample_case_files(ctx.cases_dir)) {
        const model::DemCase c = input::load_dem_case(f);
        for (const std::string_view file : model::statistics_files)
            needed.push_back("samples/" + sample_folder_name(c) + "/" + std::string(file));
    }
    for (const auto& need : needed)
        if (!fs::exists(fs::path(results) / need))
            throw InputError((fs::path(results) / need).string(), "dem results", results,
                             "missing: run tribo paper --fresh, or tribo dem-results --out " + results);
}

// 2. Calibration.
std::string calibration_section(const Context& ctx, const StagedDirectory& dir, const PaperProgress& progress,
                                PaperSummary& sum) {
    progress("calibration (Eqs. 13-15 against Tables 1-6)");
    const Calibration cal = calibrate_paper(ctx.cases_dir + "/paper");
    std::string body = "## 2. Calibration of the charging parameters\n\n";
    std::string cal_csv;
    for (const Table& t : cal.tables) {
        body += markdown(t);
        CsvRows c = t.csv_rows();
        c.comment = t.title;
        cal_csv += c.str() + "\n";
    }
    for (const auto& c : cal.checks)
        if (c.tolerance >= 0) ++sum.calibration_checks, sum.calibration_pass += c.passes();
    body += fmt::format("Checks within their tolerance: {} of {}. Numbers: `calibration.csv`.\n\n", sum.calibration_pass,
                        sum.calibration_checks);
    dir.write("calibration.csv", cal_csv);
    return body;
}

// 3.1 The DEM: pitch sweep (Fig. 6).
std::string sweep_section(const std::string& results, const StagedDirectory& dir, const PaperProgress& progress) {
    progress("DEM: the pitch sweep (Fig. 6)");
    std::string body = fmt::format("## 3. The DEM charger\n\nDEM results read from `{}` (produced by our own DEM; see its README.md "
                                   "for the commands and seeds).\n\n### 3.1 Pitch sweep (Section 3.3, Fig. 6)\n\n```\n{}```\n\n",
                                   results, read_whole_file(results + "/sweep/sweep.txt"));
    const input::CsvTable sweep = input::CsvTable::load(results + "/sweep/sweep.csv");
    dir.write("sweep.csv", read_whole_file(results + "/sweep/sweep.csv"));
    dir.write("welch.csv", read_whole_file(results + "/sweep/welch.csv"));
    for (const auto& f :
         {figures::sweep_metric(sweep, "fig6-pw-area", "pw_area_rate_mean_m2_s", "pw_area_rate_ci95_m2_s", 1e6,
                                "particle-wall contact area per particle per second (mm²/s)", "Particle-wall contact area (Fig. 6)"),
          figures::sweep_metric(sweep, "fig6-pp-area", "pp_area_rate_mean_m2_s", "pp_area_rate_ci95_m2_s", 1e6,
                                "particle-particle contact area per particle per second (mm²/s)", "Particle-particle contact area (Fig. 6)"),
          figures::sweep_metric(sweep, "fig6-ratio", "pw_over_pp_mean", "pw_over_pp_ci95", 1.0, "PW / PP contact area (-)",
                                "Ratio of particle-wall to particle-particle contact area (Fig. 6)"),
          figures::sweep_metric(sweep, "fig6-residence", "residence_mean_s", "residence_ci95_s", 1.0, "mean residence time (s)",
                                "Residence time in the charger")})
        body += embed_figure(f, dir);
    return body;
}

// 3.2 The DEM: bulk charges against the experiments; appends to `body`.
DemComparison bulk_charge_section(const std::string& results, const StagedDirectory& dir, const PaperProgress& progress,
                                  PaperSummary& sum, std::string& body) {
    progress("DEM: bulk charges against the experiments");
    DemComparison dem = dem_comparison(results + "/samples");
    sum.dem_samples = dem.baffle.n, sum.dem_inside = dem.baffle.inside, sum.dem_intersect = dem.baffle.intersects;
    body += "### 3.2 Bulk charge of every sample\n\n" + markdown(dem.table);
    write_csv(dir, "dem_bulk.csv", dem.table);
    return dem;
}

// 4.1-4.3 The reduced models: population balance, prediction intervals, predictor; appends to `body`.
ReducedAllResult reduced_models_section(const PaperOptions& o, const Context& ctx, const std::string& results,
                                        const StagedDirectory& dir, const PaperProgress& progress, PaperSummary& sum,
                                        std::string& body) {
    progress("population balance for every sample, prediction intervals, predictor");
    ReducedAllOptions ro;
    ro.cases_dir = ctx.cases_dir;
    ro.dem_dir = results + "/samples";
    ro.replicates = o.replicates;
    ro.seed = o.seed;
    ro.interval_draws = o.interval_draws;
    ReducedAllResult red = reduced_all(ro);
    sum.predictor_mixtures = red.mixtures_with_experiment, sum.predictor_inside = red.mixtures_inside;
    sum.predictor_intersect = red.mixtures_intersect;
    sum.interval_samples = red.interval_with_experiment, sum.interval_inside = red.interval_inside;
    sum.surrogate_rows = red.rows, sum.surrogate_beyond_3se = red.rows_beyond_3sigma;
    body += "## 4. The reduced models\n\n### 4.1 Population balance against the DEM\n\n" +
            tables_markdown({&red.surrogate, &red.assumptions}) + "### 4.2 Prediction intervals\n\n" + markdown(red.interval) +
            "### 4.3 Linear-combination predictor (Section 5.2)\n\n" + markdown(red.predictor);
    write_csv(dir, "surrogate.csv", red.surrogate);
    write_csv(dir, "interval.csv", red.interval);
    write_csv(dir, "assumptions.csv", red.assumptions);
    write_csv(dir, "predictor.csv", red.predictor);
    for (const auto& s : red.samples) dir.write("bands-" + s.c.name + ".csv", bands_csv(s).str());
    dir.write("exit_charges.csv", exit_distribution_csv(red.samples).str());
    return red;
}

// 4.4 Figures: bulk charge against the experiments (Figs. 10-15).
std::string bulk_figures_section(const ReducedAllResult& red, const DemComparison& dem, const StagedDirectory& dir,
                                 const PaperProgress& progress) {
    progress("figures: bulk charge against experiment (Figs. 10-15)");
    std::map<std::string, const MixturePrediction*> mixture;
    for (const auto& m : red.mixtures) mixture[m.id] = &m;
    std::map<std::string, std::vector<figures::BulkRow>> groups;
    for (const auto& s : red.samples) {
        figures::BulkRow r;
        r.label = s.c.name;
        r.experiment = s.experiment;
        if (auto it = dem.baffle_range.find(s.c.name); it != dem.baffle_range.end()) r.has_dem = true, r.dem = it->second;
        std::vector<std::string> names;
        for (const auto& set : s.prediction.sets) names.push_back(set.channel);
        r.has_population = reduced::are_corners(names);
        for (std::size_t k = 0; k < 3 && r.has_population; ++k) r.population[k] = s.prediction.sets[k].bulk_mean_C;
        if (auto it = mixture.find(s.c.name); it != mixture.end())
            r.has_predictor = true, r.predictor = to_array(it->second->prediction.bulk_C);
        groups[class_of(s.c.name)].push_back(r);
    }
    std::string body = "### 4.4 Figures: bulk charge against the experiments\n\n";
    const std::vector<std::tuple<std::string, std::string, std::string>> figs = {
        {"ssss", "fig10-ssss", "Single species, single size (Fig. 10)"},
        {"ssms", "fig12-ssms", "Single species, two sizes (Fig. 12)"},
        {"msss", "fig13-msss", "Several species, single size (Fig. 13)"},
        {"msms", "fig14-msms", "Several species, several sizes (Fig. 14)"}};
    for (const auto& [cls, name, title] : figs)
        if (groups.count(cls)) body += embed_figure(figures::bulk_comparison(name, "Bulk charge: " + title, groups[cls]), dir);
    if (auto it = mixture.find("five-part"); it != mixture.end()) {
        figures::BulkRow r;
        r.label = "five-part";
        r.has_predictor = true;
        r.predictor = to_array(it->second->prediction.bulk_C);
        body += embed_figure(figures::bulk_comparison("fig15-five-part", "Five-part mixture: predicted bulk charge (Fig. 15; no "
                                                                         "published measurement)", {r}), dir);
    }
    return body;
}

// 4.5 Change in surface charge density (Fig. 11) and 4.6 charge versus residence time.
std::string density_residence_section(const PaperOptions& o, const Context& ctx, const ReducedAllResult& red,
                                      const DemComparison& dem, const StagedDirectory& dir, const PaperProgress& progress) {
    progress("figures: surface charge density (Fig. 11) and charge versus residence time");
    const input::CsvTable exp = input::CsvTable::load(ctx.cases_dir + "/paper/experiments.csv");
    std::vector<figures::DensityRow> density;
    for (const auto& s : red.samples) {
        if (class_of(s.c.name) != "ssss" || s.c.species[0].material != "PTFE") continue;
        const auto& sp = s.c.species[0];
        const double S = charging::sphere_surface(sp.radius_m), n = sp.count;
        figures::DensityRow r;
        r.radius_m = sp.radius_m;
        if (auto it = dem.baffle_range.find(s.c.name); it != dem.baffle_range.end())
            for (int k = 0; k < 3; ++k) r.dem[k] = (it->second[k] / n - sp.initial_charge_C) / S;
        if (s.prediction.sets.size() != 3) continue;  // the corners (checked above for the bulk figure)
        for (int k = 0; k < 3; ++k) r.population[k] = (s.prediction.sets[k].bulk_mean_C / n - sp.initial_charge_C) / S;
        if (s.experiment.has)
            r.has_experiment = true, r.experiment = (s.experiment.value_C / n - sp.initial_charge_C) / S,
            r.experiment_ci = s.experiment.ci95_C / n / S;
        density.push_back(r);
    }
    std::string body = "### 4.5 Change in surface charge density (Fig. 11)\n\n";
    body += embed_figure(figures::surface_density_change(density), dir);
    body += fmt::format("### 4.6 Charge versus residence time\n\nPopulation balance (avg set, {} replicates pooled): median and "
                        "bands over the particles still inside at each time since entry; points: the DEM's particles at their exit.\n\n",
                        o.replicates);
    for (const auto& s : red.samples)
        if (s.c.name == "ssss-ptfe-0.794" || s.c.name == "ssss-ptfe-1.59" || s.c.name == "ssss-ptfe-1.98" ||
            s.c.name == "msss-ptfe-pvc-pa66")
            for (std::size_t sp = 0; sp < s.c.species.size(); ++sp) body += embed_figure(figures::residence_bands(s, sp), dir);
    return body;
}

// 5. Feed rate.
std::string feed_rate_section(const PaperOptions& o, const Context& ctx, const std::vector<std::string>& feed_dirs,
                              const StagedDirectory& dir, const PaperProgress& progress) {
    progress("feed rate: 0.794 mm PTFE");
    FeedStudyOptions fo;
    fo.cases_dir = ctx.cases_dir;
    fo.dem_dirs = feed_dirs;
    fo.feeds_per_s = {10, 20, 30, 46, 60, 80, 107, 130, 160, 200};
    fo.replicates = o.replicates;
    fo.seed = o.seed;
    const FeedStudyResult feed = feed_study(ctx.cases_dir + "/samples/ssss-ptfe-0.794.toml", fo);
    std::string body =
        "## 5. Feed rate (beyond the paper)\n\n" + tables_markdown({&feed.runs_table, &feed.fit_table, &feed.prediction_table});
    write_csv(dir, "feed_runs.csv", feed.runs_table);
    write_csv(dir, "feed_prediction.csv", feed.prediction_table);
    body += embed_figure(figures::feed_rate(feed, "ssss-ptfe-0.794"), dir);
    return body;
}

// The counts of the comparisons that a shipped result makes (Section 6: calibrated inputs; Section 7:
// the cross-check), as rows of the agreement table.
std::string shipped_count_rows(const UnpublishedCounts& un, const ShippedCrosscheck& xc) {
    std::string rows;
    if (un.honest)
        rows += fmt::format("| DEM with calibrated inputs and their uncertainty: average inside the range | {} of {} |\n",
                            un.honest_inside, un.n);
    if (un.honest_scaled)
        rows += fmt::format("| ... with the uncertainty scaled by the fit's misfit (post hoc, not blind): average inside the range | "
                            "{} of {} |\n",
                            un.honest_scaled_inside, un.n);
    if (un.fit) {
        rows += fmt::format("| Calibration targets (paper's own simulation), fitted inputs: PP/PW inside its 95% CI | {} of {} |\n",
                            un.fit_pp_inside, un.fit_rows);
        rows += fmt::format("| Calibration targets: both sorted range ends within 25% | {} of {} |\n", un.fit_ends_within, un.fit_rows);
    }
    if (un.holdup)
        rows += fmt::format("| DEM with the second calibration (hold-up feed): average inside the min-max range; with its "
                            "uncertainty | {} of {}; {} of {} |\n",
                            un.holdup_inside, un.n, un.holdup_honest_inside, un.n);
    if (un.fit_holdup) {
        rows += fmt::format("| Calibration targets, second calibration (hold-up feed; chi^2 {:.4g} against the first's {:.4g}): "
                            "PP/PW inside its CI; both ends within 25% | {} of {}; {} of {} |\n",
                            un.fit_holdup_chi2, un.fit_chi2, un.fit_holdup_pp_inside, un.fit_rows, un.fit_holdup_ends_within,
                            un.fit_rows);
    }
    if (un.bare_tube_spread)
        rows += fmt::format("| Bare tube (Table 8), calibrated inputs, inlet spread at its report value: average inside | {} of {} |\n",
                            un.bare_tube_spread_inside, un.bare_tube_spread_n);
    if (xc.shipped)
        rows += fmt::format("| Our DEM against LIGGGHTS (Section 7): quantities agreeing within their combined 95% CI, ours on "
                            "the exact helicoid / on LIGGGHTS' baffle mesh (CI half-widths under 5%: {} of {}); the bare tube | "
                            "{} / {} of {}; {} of {} |\n",
                            xc.baffle.narrow, xc.baffle.quantities, xc.baffle.agree, xc.baffle.agree_same_surface,
                            xc.baffle.quantities, xc.bare_tube.agree, xc.bare_tube.quantities);
    return rows;
}

// The head of report.md: provenance, then the agreement counts of every comparison.
std::string report_head(const PaperOptions& o, const Context& ctx, const std::string& results, const PaperSummary& sum,
                        const DemComparison& dem, const ReducedAllResult& red, const UnpublishedCounts& un,
                        const ShippedCrosscheck& xc) {
    std::string head = "# tribo report\n\n";
    head += fmt::format("Program version {}; command `{}`; DEM results `{}`; population-balance seed {} ({} replicates); "
                        "materials `{}` (copied beside this report). Wall time {:.1f} s.\n\n",
                        program_version(), ctx.command_line, results, o.seed, o.replicates, ctx.materials_path(), sum.wall_s);
    head += "## Agreement counts\n\n| comparison | count |\n|---|---|\n";
    // Every count set beside the paper's is on the same criterion, the paper's worked out from its rows.
    const PaperAgreement paper = paper_agreement(ctx.cases_dir + "/paper");
    const DemComparison cal_dem = un.calibrated ? dem_comparison(results + "/calibrated/samples") : DemComparison{};
    const SampleRanges* cal_ranges = un.calibrated ? &cal_dem.baffle_range : nullptr;
    head += count_rows_literature(paper, dem.baffle_range);
    if (un.calibrated)
        head += fmt::format("| DEM with calibrated inputs (Section 6): average inside the min-max range | {} of {} |\n",
                            un.calibrated_inside, un.n);
    head += count_rows_calibrated(paper, dem.baffle_range, cal_ranges);
    head += shipped_count_rows(un, xc);
    head += fmt::format("| Predictor: experimental average inside the predicted range | {} of {} |\n", red.mixtures_inside,
                        red.mixtures_with_experiment);
    head += fmt::format("| Predictor: experimental CI intersecting the range (paper: all 8) | {} of {} |\n", red.mixtures_intersect,
                        red.mixtures_with_experiment);
    head += fmt::format("| Population balance: experimental average inside its 95% prediction interval | {} of {} |\n",
                        red.interval_inside, red.interval_with_experiment);
    head += fmt::format("| Population balance against the DEM (in-sample): rows beyond 3 sigma (3 SE alone) | {} of {} ({} of {}) |\n",
                        red.rows_beyond_3sigma, red.rows, red.rows_beyond_3se, red.rows);
    head += fmt::format("| Calibration checks within tolerance | {} of {} |\n\n", sum.calibration_pass, sum.calibration_checks);
    head += stated_count_note(paper);
    return head;
}

// The materials file beside the report and the folder's provenance (run.toml).
void write_provenance(const StagedDirectory& dir, const PaperOptions& o, const Context& ctx, const std::string& results) {
    dir.write("materials.toml", read_whole_file(ctx.materials_path()));
    dir.write("run.toml", input::TomlLines()
                              .comment("provenance of this result folder")
                              .add("program", "tribo")
                              .add("version", program_version())
                              .add("command_line", ctx.command_line)
                              .add("materials_file", ctx.materials_path())
                              .add("dem_results", results)
                              .add("fresh", o.fresh)
                              .add("seed", o.seed)
                              .add("replicates", o.replicates)
                              .add("interval_draws", o.interval_draws)
                              .str());
}

// The report into `dir`, committed when complete: the sections in the order of report.md, each
// started by a progress step (which also stops at an interrupt before anything is committed).
PaperSummary write_paper(StagedDirectory& dir, const PaperOptions& o, const Context& ctx, const std::atomic<bool>* stop) {
    const auto start = std::chrono::steady_clock::now();
    PaperSummary sum;
    int step = 0;
    const int steps = 16 + (o.fresh ? 1 : 0);
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    const PaperProgress progress = [&](const std::string& what) {
        throw_if_interrupted("interrupted: nothing was written");
        ++step;
        if (o.quiet) return;
        const double t = elapsed();
        const double eta = step > 1 ? t / (step - 1) * (steps - step + 1) : 0.0;
        std::cerr << fmt::format("[{:2}/{}] {} (elapsed {:.1f} s{})\n", std::min(step, steps), steps, what, t,
                                 step > 1 ? fmt::format(", about {:.0f} s left", eta) : "");
    };
    const auto lib = input::MaterialLibrary::load(ctx.materials_path());

    const std::string results = dem_results_folder(dir, o, ctx, progress, stop);
    check_dem_results(ctx, results);
    const std::vector<std::string> feed_dirs = feed_run_dirs(results);

    std::string body;
    body += verification_section(lib, ctx, dir, progress);                      // 1. Verification
    body += calibration_section(ctx, dir, progress, sum);                       // 2. Calibration
    body += sweep_section(results, dir, progress);                              // 3.1 The DEM: pitch sweep
    const DemComparison dem = bulk_charge_section(results, dir, progress, sum, body);  // 3.2 bulk charges
    const ReducedAllResult red = reduced_models_section(o, ctx, results, dir, progress, sum, body);  // 4. reduced models
    body += bulk_figures_section(red, dem, dir, progress);
    body += density_residence_section(o, ctx, red, dem, dir, progress);
    body += feed_rate_section(o, ctx, feed_dirs, dir, progress);                // 5. Feed rate

    // 6. What the paper does not publish.
    progress("what the paper does not publish: declared inputs, screening, fit, three columns");
    UnpublishedCounts un;
    body += unpublished_section(ctx, results, dir, un);
    if (un.calibrated) sum.calibrated_inside = un.calibrated_inside;
    if (un.honest) sum.honest_inside = un.honest_inside;

    // 7. The cross-check of our DEM by LIGGGHTS (shipped).
    ShippedCrosscheck xc;
    body += crosscheck_section(results, dir, xc);

    // 8. The design study (shipped).
    body += design_section(results);

    progress("report");
    sum.wall_s = elapsed();
    for (const auto& f : fs::directory_iterator(dir.file("figures"))) sum.figures += f.path().extension() == ".png";
    dir.write("report.md", report_head(o, ctx, results, sum, dem, red, un, xc) + body);
    write_provenance(dir, o, ctx, results);
    throw_if_interrupted("interrupted: nothing was written");
    dir.commit();
    return sum;
}
}  // namespace

PaperSummary run_paper(const PaperOptions& o, const Context& ctx, const std::atomic<bool>* stop) {
    StagedDirectory dir(o.out, replace_policy(ctx));
    try {
        return write_paper(dir, o, ctx, stop);
    } catch (const Interrupted&) {
        // With --fresh the DEM runs are the costly part: what they made (the complete
        // dem-results, or the finished runs of an interrupted one, moved to
        // dem-results.interrupted by produce_dem_results) is kept under OUT.interrupted.
        std::error_code ec;
        const bool complete = fs::exists(dir.file("dem-results"), ec);
        if (!o.fresh || (!complete && !fs::exists(dir.file("dem-results.interrupted"), ec))) throw;
        const fs::path kept = dir.commit_interrupted();
        if (complete)
            throw Interrupted(fmt::format("interrupted after the DEM runs: they are complete in {0}/dem-results ({1} was not "
                                          "touched); `tribo paper --dem-results {0}/dem-results --out {1}` writes the report "
                                          "from them",
                                          kept.string(), o.out));
        throw Interrupted(fmt::format("interrupted during the DEM runs: the finished runs are in {}/dem-results.interrupted ({} "
                                      "was not touched); a rerun starts them again",
                                      kept.string(), o.out));
    }
}

}  // namespace tribo::study
