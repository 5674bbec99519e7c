#include "app/cli_dem_results.h"

#include "io/interrupt.h"
#include "study/campaigns/dem_results.h"

#include <iostream>
#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

void add_dem_results_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    auto o = std::make_shared<study::DemResultsOptions>();
    CLI::App* cmd = app.add_subcommand("dem-results", "rerun every DEM result tribo paper reads (samples, sweep, feed rates) "
                                                      "into one compact folder, e.g. cases/dem-results");
    cmd->add_option("--out", o->out, "result folder (replaced as a whole when complete)")->required();
    cmd->add_option("--jobs", o->jobs, "worker threads (default: all cores)");
    cmd->add_option("--inputs", o->inputs_file,
                    "declared input values for every run (tribo fit's calibrated_inputs.toml; with its CIs also the honest interval)");
    cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
    cmd->add_flag("!--no-near-field", o->near_field, "every run without Eq. 22's near field (stated in run.toml)");
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            study::produce_dem_results(ctx, *o, &io::install_interrupt_handler());
            std::cout << "wrote " << o->out << "\n";
        };
    });
}

}  // namespace tribo::app
