#include "app/cli_paper.h"

#include "io/interrupt.h"
#include "study/report/paper_report.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

void add_paper_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    auto o = std::make_shared<PaperOptions>();
    CLI::App* cmd = app.add_subcommand("paper", "the main job: verification, calibration, DEM results, reduced models, "
                                                "predictor and feed study; writes DIR/report.md with figures and CSVs");
    cmd->add_option("--out", o->out, "result folder (replaced as a whole when complete)")->capture_default_str();
    cmd->add_option("--dem-results", o->dem_results, "DEM results to read (default: CASES/dem-results)");
    cmd->add_flag("--fresh", o->fresh, "rerun the DEM first (every sample, the sweep, the feed runs: minutes)");
    cmd->add_option("--seed", o->seed, "seed of the population balance")->capture_default_str();
    cmd->add_option("--replicates", o->replicates, "population-balance replicates")->capture_default_str()->check(CLI::Range(2, 10000));
    cmd->add_option("--interval-draws", o->interval_draws, "parameter draws per prediction interval")
        ->capture_default_str()
        ->check(CLI::Range(2, 100000));
    cmd->add_option("--jobs", o->jobs, "worker threads for --fresh (default: all cores)");
    cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            const PaperSummary s = run_paper(*o, ctx, &io::install_interrupt_handler());
            std::cout << fmt::format("wrote {}/report.md ({} figures, {:.1f} s). DEM: experiment inside {} of {}, CI "
                                     "intersecting {} of {}; predictor: inside {} of {}, intersecting {} of {}; population "
                                     "balance beyond 3 sigma of the DEM: {} of {} rows; calibration checks {} of {}.\n",
                                     o->out, s.figures, s.wall_s, s.dem_inside, s.dem_samples, s.dem_intersect, s.dem_samples,
                                     s.predictor_inside, s.predictor_mixtures, s.predictor_intersect, s.predictor_mixtures,
                                     s.surrogate_beyond_3se, s.surrogate_rows, s.calibration_pass, s.calibration_checks);
        };
    });
}

}  // namespace tribo::app
