#include "app/cli_sensitivity.h"

#include "io/interrupt.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "model/input_error.h"
#include "study/inputs/sensitivity.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace tribo::app {

void add_sensitivity_command(CLI::App& app, const study::Context& ctx, std::function<void()>& action) {
    struct Options {
        study::SensitivitySettings s;
        std::string inputs = "all";
        std::string out;
        bool resume = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "sensitivity", "Morris screening of the declared unpublished inputs (cases/unpublished.toml) on a subset of samples");
    cmd->add_option("--samples", o->s.samples, "sample case names of CASES/samples, comma-separated")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--inputs", o->inputs, "declared numeric inputs to screen, comma-separated, or all")->capture_default_str();
    cmd->add_option("--trajectories", o->s.trajectories, "Morris trajectories r (>= 2)")->capture_default_str();
    cmd->add_option("--levels", o->s.levels, "grid levels p (even, >= 2)")->capture_default_str();
    cmd->add_option("--seed", o->s.seed, "seed of the design")->capture_default_str();
    auto* check = cmd->add_option("--check-seed", o->s.check_seed,
                                  "also run a second design with this seed and print the Spearman rank correlation of "
                                  "mu* between the seeds (doubles the cost)");
    cmd->add_option("--jobs", o->s.jobs, "worker threads (default: all cores)");
    cmd->add_option("--out", o->out, "result folder (design.csv, runs.csv, effects.csv, tornado-*.png, run.toml); "
                                     "the runs are cached in OUT.cache")
        ->required();
    cmd->add_flag("--resume", o->resume, "continue from the runs cached in OUT.cache (an error if there is none); "
                                         "without it an existing cache is used as well");
    cmd->add_flag("--quiet", o->s.quiet, "no progress on stderr");
    cmd->add_flag("!--no-near-field", o->s.near_field,
                  "leave Eq. 22's near field out of the runs (13x faster at a hold-up of 30; stated in run.toml and the cache)");
    cmd->callback([o, check, &ctx, &action] {
        action = [o, check, &ctx] {
            study::SensitivitySettings s = o->s;
            s.check = check->count() > 0;
            s.inputs.clear();
            {
                std::string rest = o->inputs;
                for (std::size_t pos; (pos = rest.find(',')) != std::string::npos; rest.erase(0, pos + 1))
                    s.inputs.push_back(rest.substr(0, pos));
                s.inputs.push_back(rest);
            }
            if (s.inputs.size() > 1 && std::find(s.inputs.begin(), s.inputs.end(), "all") != s.inputs.end())
                throw InputError("command line", "--inputs", o->inputs, "'all' stands alone");
            const study::SensitivityPlan plan = study::plan_sensitivity(ctx.cases_dir, s);
            std::string out = o->out;
            while (out.size() > 1 && out.back() == '/') out.pop_back();
            const std::string cache_dir = out + ".cache";
            const bool had_cache = std::filesystem::exists(cache_dir);
            if (o->resume && !had_cache)
                throw InputError("command line", "--resume", out, "no cache of an earlier run at " + cache_dir);

            if (!s.near_field) std::cout << "Near field (Eq. 22): left out of every run (--no-near-field)\n";
            std::cout << fmt::format(
                "Morris screening: k = {} inputs, r = {} trajectories, p = {} levels, seed {}{}: {} points per design\n",
                plan.ranges.size(), plan.r, plan.p, plan.designs[0].seed,
                plan.designs.size() > 1 ? fmt::format(" (check seed {})", plan.designs[1].seed) : "",
                plan.designs[0].points.size());
            std::string samples;
            for (const auto& smp : plan.samples) samples += (samples.empty() ? "" : ", ") + smp.name;
            std::cout << "Samples standing for all 15: " << samples
                      << (plan.samples.size() == 2 && samples == "ssms-ptfe, msss-ptfe-pvc"
                              ? " (the default: they carry PTFE, PVC and a size mixture)"
                              : "")
                      << "\n";
            std::string readings;
            for (const auto& n : plan.not_screened) readings += (readings.empty() ? "" : ", ") + n;
            if (!readings.empty())
                std::cout << "Not screened (readings, no numerical range): " << readings << "\n";
            if (had_cache) std::cout << "Resuming from the runs cached in " << cache_dir << "\n";

            io::StagedDirectory dir(out, replace_policy(ctx));
            const std::atomic<bool>& stop = io::install_interrupt_handler();
            const study::SensitivityOutcome r =
                study::run_sensitivity(plan, study::dem_evaluator(s.near_field), cache_dir + (s.near_field ? "" : "-no-near-field"), s.jobs,
                                       &stop, s.quiet);
            if (!r.complete || stop.load())
                throw io::Interrupted(fmt::format("interrupted: {} of {} runs are cached in {}; the same command resumes",
                                                  r.runs_from_cache + r.runs_evaluated, r.runs_needed,
                                                  cache_dir + (s.near_field ? "" : "-no-near-field")));
            dir.write("design.csv", study::design_csv(plan));
            dir.write("runs.csv", study::runs_csv(plan, r));
            dir.write("effects.csv", study::effects_csv(plan, r));
            if (plan.designs.size() > 1) dir.write("seed_check.csv", study::seed_check_csv(plan, r));
            const std::string ranking = study::ranking_text(plan, r);
            dir.write("ranking.txt", ranking);
            study::write_tornado_figures(plan, r, dir.file("").string());
            dir.write("run.toml", study::sensitivity_provenance(plan, r, ctx.command_line, cache_dir));
            dir.commit();
            std::cout << ranking;
            std::cout << fmt::format("\n{} distinct runs: {} from the cache, {} run now, {} failed; a run took {:.1f} s of "
                                     "wall time on average; study wall time {:.1f} s\n",
                                     r.runs_needed, r.runs_from_cache, r.runs_evaluated, r.runs_failed,
                                     r.runs_needed > r.runs_failed ? r.all_runs_wall_s / (r.runs_needed - r.runs_failed) : 0.0, r.wall_s);
            for (const std::string& f : r.failures) std::cout << "  failed: " << f << "\n";
            if (r.runs_incomplete > 0)
                std::cout << fmt::format("{} incomplete runs (clogged or time-limited), left out of every effect:\n",
                                         r.runs_incomplete);
            for (const std::string& f : r.incomplete) std::cout << "  incomplete: " << f << "\n";
            std::cout << "wrote " << dir.final_path().string() << "\n";
        };
    });
}

}  // namespace tribo::app
