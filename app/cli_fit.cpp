#include "app/cli_fit.h"

#include "io/interrupt.h"
#include "model/input_error.h"
#include "study/inputs/fit_study.h"

#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

void add_fit_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    auto s = std::make_shared<FitSettings>();
    CLI::App* cmd = app.add_subcommand(
        "fit", "calibrate at most four declared unpublished inputs against the paper's own simulation (never the experiments)");
    cmd->add_option("--targets", s->targets_path,
                    "target simulation outputs (simulation_calibration.csv format; default: CASES/paper/simulation_calibration.csv)");
    auto* inputs = cmd->add_option("--inputs", s->inputs, "declared input names (cases/unpublished.toml), one to four")
                       ->delimiter(',');
    auto* check = cmd->add_option("--check", s->check_file,
                                  "fit nothing: the target cases once at this file's declared input values (an [inputs] "
                                  "table: numbers, readings by name) with the fit's counts and chi^2")
                      ->check(CLI::ExistingFile);
    inputs->excludes(check);
    cmd->add_option("--fixed", s->fixed_file,
                    "declared values held in every run of the fit, not fitted (an [inputs] table; readings by name)")
        ->check(CLI::ExistingFile)
        ->excludes(check);
    cmd->add_option("--method", s->method, "surface (quadratic response surface on a Sobol' design) or direct")
        ->capture_default_str();
    cmd->add_option("--points", s->points, "design points of the surface (0: 3 x the quadratic's terms)")->capture_default_str();
    cmd->add_option("--jobs", s->jobs, "worker threads (default: all cores)");
    cmd->add_option("--out", s->out, "result folder; the runs are cached in OUT.cache/ so that a rerun resumes")->required();
    cmd->add_flag("--quiet", s->quiet, "no progress on stderr");
    cmd->add_flag("--scale-covariance", s->scale_covariance,
                  "widen the CIs by the misfit: covariance x chi^2/dof when above 1, Student's t (stated in fit.txt)");
    cmd->add_flag("!--no-near-field", s->near_field,
                  "leave Eq. 22's near field out of the runs (13x faster at a hold-up of 30; stated in fit.txt and run.toml)");
    cmd->callback([s, &ctx, &action] {
        action = [s, &ctx] {
            FitSettings run = *s;
            if (run.targets_path.empty()) run.targets_path = ctx.paper_data("simulation_calibration.csv");
            if (run.jobs < 0) throw InputError("command line", "--jobs", std::to_string(run.jobs), "must be >= 0");
            run.command_line = ctx.command_line;
            if (!run.check_file.empty()) return write_check(ctx, run, &io::install_interrupt_handler());
            if (run.inputs.empty()) throw InputError("command line", "--inputs", "", "name the inputs to fit (or give --check FILE)");
            write_fit(ctx, run, &io::install_interrupt_handler());
            io::throw_if_interrupted("interrupted: the runs done are cached in " + run.out + ".cache; rerun to resume");
        };
    });
}

}  // namespace tribo::app
