#include "app/cli_crosscheck.h"

#include "io/interrupt.h"
#include "study/campaigns/crosscheck.h"

#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

void add_crosscheck_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    auto s = std::make_shared<CrosscheckSettings>();
    CLI::App* cmd = app.add_subcommand(
        "crosscheck",
        "our DEM (on the helicoid and on LIGGGHTS' mesh) against LIGGGHTS on the same cases over seeds (under mpiexec -n N "
        "the seeds share N ranks)");
    cmd->add_option("cases", s->cases, "case files (default: samples/ssss-ptfe-1.59.toml and samples/msss-ptfe-pvc.toml)");
    cmd->add_option("--min-seeds", s->min_seeds, "seeds per case and engine before the CIs are looked at")->capture_default_str();
    cmd->add_option("--max-seeds", s->max_seeds, "at most this many seeds per case and engine")->capture_default_str();
    cmd->add_option("--target", s->target_fraction, "stop adding seeds once every CI half-width is under this fraction of its mean")
        ->capture_default_str();
    cmd->add_option("--mesh-step-deg", s->mesh_step_deg,
                    "the baffle mesh of LIGGGHTS and of our engine on it (charger.baffle_mesh_step_deg) [deg]")
        ->capture_default_str();
    cmd->add_flag("--bare-tube", s->bare_tube,
                  "also each case without its baffle, the inlet's lateral spread at the middle of its declared range");
    cmd->add_option("--out", s->out, "result folder (crosscheck.csv, crosscheck.txt, runs.csv, run.toml)")->required();
    cmd->add_flag("--quiet", s->quiet, "no progress on stderr");
    cmd->callback([s, &ctx, &action] {
        action = [s, &ctx] {
            CrosscheckSettings run = *s;
            run.command_line = ctx.command_line;
            write_crosscheck(ctx, run, &io::install_interrupt_handler());
        };
    });
}

}  // namespace tribo::app
