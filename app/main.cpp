// tribo: command-line entry. Parses the subcommand and runs it; every error of input ends here,
// printed once with the file or option, the key and the value, and a non-zero exit code:
// 2 bad input, 1 a result that cannot be written (or another failure), 128 + signal when stopped
// by SIGINT, SIGTERM or SIGHUP, 3 when a run finished but its physical checks failed.
#include "app/cli_bench.h"
#include "app/cli_calibrate.h"
#include "app/cli_dem.h"
#include "app/cli_dem_results.h"
#include "app/cli_feed.h"
#include "app/cli_separate.h"

#include "app/cli_crosscheck.h"
#include "app/cli_fit.h"
#include "app/cli_paper.h"
#include "app/cli_reduced.h"
#include "app/cli_sensitivity.h"
#include "app/cli_sweep.h"
#include "app/cli_verify.h"
#include "io/exit_status.h"
#include "io/interrupt.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "model/input_error.h"
#include "study/core/context.h"
#include "study/job/dem_job.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>

int run(int argc, char** argv);

int main(int argc, char** argv) { return tribo::study::exit_code_for_all_ranks(run(argc, argv)); }

int run(int argc, char** argv) {
    using namespace tribo::app;
    using namespace tribo::io;
    tribo::study::Context ctx;
    const char* env = std::getenv("TRIBO_CASES");
    ctx.cases_dir = env ? env : TRIBO_DEFAULT_CASES_DIR;
    for (int i = 0; i < argc; ++i) ctx.command_line += (i ? " " : "") + std::string(argv[i]);

    CLI::App app{"tribo: DEM tribocharger design suite (after Rasera et al.). SI units inside; units in option names."};
    app.require_subcommand(1);
    app.fallthrough();
    app.set_version_flag("--version", TRIBO_VERSION);
    CLI::Option* cases = app.add_option("--cases", ctx.cases_dir,
                                        "folder holding materials.toml and paper/ (default: env TRIBO_CASES or the source tree)");
    app.add_option("--materials", ctx.materials_file, "materials file (default: CASES/materials.toml)");
    app.add_flag("--overwrite", ctx.overwrite, "replace a complete earlier result at --out (without it tribo refuses)");

    std::function<void()> action;
    add_verify_commands(app, ctx, action);
    add_dem_commands(app, ctx, action);
    add_sweep_command(app, ctx, action);
    add_fit_command(app, ctx, action);
    add_crosscheck_command(app, ctx, action);
    add_sensitivity_command(app, ctx, action);
    add_calibrate_command(app, ctx, action);
    add_reduced_command(app, ctx, action);
    add_feed_command(app, ctx, action);
    add_separate_command(app, ctx, action);
    add_dem_results_command(app, ctx, action);
    add_bench_commands(app, ctx, action);
    add_paper_command(app, ctx, action);
    install_interrupt_handler();
    // Under MPI every rank runs this: the messages every rank would print alike (a signal, bad
    // input, which every rank reads the same) come from rank 0 alone; what failed on one rank
    // only (a write, a run) is printed by that rank, naming it.
    const auto said_by_all = [] { return tribo::study::mpi_rank() == 0; };
    const auto rank_label = [] {
        const int rank = tribo::study::mpi_rank();
        return rank == 0 ? std::string("tribo: ") : "tribo (MPI rank " + std::to_string(rank) + "): ";
    };
    try {
        app.parse(argc, argv);
        ctx.cases_dir_given = env || cases->count() > 0;
        if (action) action();
        throw_if_interrupted("interrupted");
    } catch (const Interrupted& e) {
        const int sig = interrupting_signal();
        if (said_by_all()) std::cerr << "tribo: " << e.what() << " (signal " << sig << ")\n";
        return 128 + sig;
    } catch (const CLI::ParseError& e) {
        // CLI11 prints the message (or the help, exit 0); a bad option is bad input: 2, as below.
        return app.exit(e) == 0 ? 0 : 2;
    } catch (const tribo::InputError& e) {
        if (said_by_all()) std::cerr << "tribo: error: " << e.what() << "\n";
        return 2;
    } catch (const ChecksFailed& e) {
        std::cerr << "tribo: " << e.what() << "\n";
        return exit_checks_failed;
    } catch (const RunIncomplete& e) {
        std::cerr << "tribo: " << e.what() << "\n";
        return exit_run_incomplete;
    } catch (const OutputError& e) {
        std::cerr << rank_label() << "error: cannot write the result: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << rank_label() << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
