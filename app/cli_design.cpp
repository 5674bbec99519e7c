#include "app/cli_design.h"

#include "io/interrupt.h"
#include "study/design/design_study.h"

#include <memory>

namespace tribo::app {

using namespace tribo::study;

void add_design_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    auto o = std::make_shared<DesignStudyOptions>();
    CLI::App* cmd = app.add_subcommand("design", "a charge-aware, clog-aware design study of a charger: DEM runs over a design of "
                                                 "the variables, response surfaces, the best design confirmed against the paper's");
    cmd->add_option("design", o->design_file, "the design file, e.g. cases/design/paper-charger.toml")->required();
    cmd->add_option("--out", o->out, "result folder; the runs are cached in OUT.cache/ so that a rerun resumes")->required();
    cmd->add_option("--jobs", o->jobs, "DEM runs at once (0: one per core)")->capture_default_str()->check(CLI::Range(0, 256));
    cmd->add_option("--max-candidates", o->max_candidates, "proposed designs confirmed in turn until one has no clogged replicate")
        ->capture_default_str()
        ->check(CLI::Range(1, 20));
    cmd->add_flag("--quiet", o->quiet, "no progress line");
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] { run_design_study(ctx, *o, &io::install_interrupt_handler()); };
    });
}

}  // namespace tribo::app
