#include "app/cli_sweep.h"
#include "input/dem_case.h"
#include "input/unpublished.h"

#include "io/interrupt.h"
#include "io/result_folder.h"
#include "model/input_error.h"
#include "study/campaigns/sweep.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

void add_sweep_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    struct Options {
        std::string case_file, inputs_file;
        bool near_field = true;
        SweepSettings s;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("sweep", "the pitch sweep (Fig. 6): five pitch angles, replicate seeds, Welch tests");
    cmd->add_option("--case", o->case_file, "base case (default: CASES/sweep/ptfe-3.18.toml)");
    cmd->add_option("--pitches", o->s.pitches_deg, "pitch angles [deg]")->capture_default_str();
    cmd->add_option("--replicates", o->s.replicates, "seeds per design")->capture_default_str()->check(CLI::Range(2, 1000));
    cmd->add_option("--jobs", o->s.jobs, "worker threads (default: all cores)");
    cmd->add_option("--out", o->s.out, "result folder (sweep.csv, welch.csv, sweep.txt, sweep_outcomes.csv and .txt, runs/...)");
    cmd->add_flag("--quiet", o->s.quiet, "no progress on stderr");
    cmd->add_option("--inputs", o->inputs_file,
                    "declared input values for every run (tribo fit's calibrated_inputs.toml); a calibrated feed is "
                    "replaced by the sweep's own, CASES/fits/sweep-feed.toml, as tribo dem-results does");
    cmd->add_flag("!--no-near-field", o->near_field, "every run without Eq. 22's near field (stated in case.toml)");
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            const std::string path = o->case_file.empty() ? ctx.cases_dir + "/sweep/ptfe-3.18.toml" : o->case_file;
            model::DemCase base = input::load_dem_case(path, ctx.materials_default());
            if (!o->inputs_file.empty()) {
                if (base.unpublished_path.empty())
                    throw InputError(path, "case.unpublished", "", "--inputs needs a case that declares its unpublished inputs");
                const input::InputOverlay overlay =
                    input::load_input_overlay(o->inputs_file, input::load_declared_inputs(base.unpublished_path));
                base = sweep_base_case(path, overlay.values, o->inputs_file, ctx.cases_dir + "/fits/sweep-feed.toml");
            }
            if (!o->near_field) base.charging.near_field = false;
            for (double p : o->s.pitches_deg) {
                model::DemCase at = base;  // each design must be a valid case (finite, nonzero, at most 3600 deg)
                at.charger.pitch_angle_deg = p;
                try {
                    input::validate(at, input::case_library(at));
                } catch (const InputError& e) {
                    throw InputError("command line", "--pitches", fmt::format("{}", p), e.what());
                }
            }
            if (o->s.jobs < 0) throw InputError("command line", "--jobs", std::to_string(o->s.jobs), "must be >= 0");
            SweepSettings s = o->s;
            s.command_line = ctx.command_line;
            std::unique_ptr<io::StagedDirectory> dir;
            if (!s.out.empty()) {
                dir = std::make_unique<io::StagedDirectory>(s.out, replace_policy(ctx));
                s.out = dir->file("").string();
                if (!s.out.empty() && s.out.back() == '/') s.out.pop_back();
            }
            std::vector<DesignResult> results;
            try {
                results = run_sweep(base, s, &io::install_interrupt_handler());
            } catch (const io::Interrupted&) {  // a signal inside a run's loading: the same clean stop
                if (!dir) throw;
                const auto kept = dir->commit_interrupted();
                throw io::Interrupted("interrupted: the runs done so far are in " + kept.string());
            }
            if (dir && io::install_interrupt_handler().load()) {
                const auto kept = dir->commit_interrupted();
                throw io::Interrupted("interrupted: the runs done so far are in " + kept.string());
            }
            io::throw_if_interrupted("interrupted");
            const std::string report = sweep_report(results);
            const std::string outcomes = sweep_outcomes_report(results);
            std::cout << report << outcomes;
            if (dir) {
                dir->write("sweep.txt", report);
                dir->write("sweep.csv", sweep_csv(results));
                dir->write("welch.csv", welch_csv(results));
                dir->write("sweep_outcomes.txt", outcomes);
                dir->write("sweep_outcomes.csv", sweep_outcomes_csv(results));
                dir->write("case.toml", input::resolved_toml(base));
                dir->write("run.toml", sweep_provenance(ctx, base.seed, s.replicates));
                dir->commit();
                std::cout << "wrote " << dir->final_path().string() << "\n";
            }
        };
    });
}

}  // namespace tribo::app
