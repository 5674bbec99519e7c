#include "app/cli_bench.h"

#include "bench/bench_dem.h"
#include "bench/bench_scale.h"
#include "bench/bench_kernels.h"
#include "bench/bench_near_field.h"
#include "bench/bench_reduced.h"

#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

namespace {

void add_kernels_command(CLI::App* bench, const Context& ctx, std::function<void()>& action) {
    auto o = std::make_shared<bench::BenchKernelsOptions>();
    CLI::App* cmd = bench->add_subcommand(
        "kernels", "the contact kernels alone on every SIMD path, data in L1 cache: ns per contact");
    cmd->add_option("--rounds", o->rounds, "alternating rounds over the paths; the fastest of each is reported")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    cmd->add_option("--repeats", o->repeats, "evaluations of the block per round and path")
        ->check(CLI::Range(1L, 100000000L))
        ->capture_default_str();
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] { bench::run_bench_kernels(ctx, *o); };
    });
}

void add_reduced_command(CLI::App* bench, const Context& ctx, std::function<void()>& action) {
    auto o = std::make_shared<bench::BenchReducedOptions>();
    CLI::App* cmd = bench->add_subcommand("reduced", "population balance for all samples x 3 sets: wall time and ratio to the DEM");
    cmd->add_option("--dem", o->dem_dir, "DEM results of tribo dem --all (default: CASES/dem-results/samples)");
    cmd->add_option("--repeats", o->repeats, "timed repetitions (the median is reported)")->capture_default_str()->check(CLI::Range(1, 10000));
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] { bench::run_bench_reduced(ctx, *o); };
    });
}

void add_near_field_command(CLI::App* bench, const Context& ctx, std::function<void()>& action) {
    auto o = std::make_shared<bench::BenchNearFieldOptions>();
    CLI::App* cmd = bench->add_subcommand(
        "near-field", "cost of Eq. 22's near field: every sample and the sweep's pitches with and without it, side by side");
    cmd->add_option("--repeats", o->repeats, "alternating runs with and without per workload (the median is reported)")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    cmd->add_flag("--quick", o->quick, "three workloads: ssss-ptfe-1.59, msss-ptfe-pa66, ssss-ptfe-1.59 at 450 deg");
    cmd->add_option("--only", o->only, "workloads whose name contains one of these (e.g. ssss-ptfe \"at 540\")");
    cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] { bench::run_bench_near_field(ctx, *o); };
    });
}

}  // namespace

void add_bench_commands(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    auto o = std::make_shared<bench::BenchDemOptions>();
    CLI::App* bench = app.add_subcommand("bench", "benchmarks that print figures (never timing asserts)");
    bench->require_subcommand(1);
    add_reduced_command(bench, ctx, action);
    add_kernels_command(bench, ctx, action);
    add_near_field_command(bench, ctx, action);
    CLI::App* dem = bench->add_subcommand("dem", "DEM workloads: particle-steps/s and contacts/s, beside LIGGGHTS if installed");
    dem->add_option("--workload", o->workload, "charger, bed or all")->capture_default_str();
    dem->add_flag("--no-liggghts", o->no_liggghts, "do not run LIGGGHTS even if it is installed");
    dem->add_option("--decks", o->decks, "folder with the LIGGGHTS decks (default: CASES/../bench/liggghts)");
    dem->add_flag("--quiet", o->quiet, "no progress on stderr");
    dem->add_option("--bed-cache", o->bed_cache,
                    "file for the settled bed: read if present, else written after settling (quick iterations)");
    dem->add_option("--steps", o->steps, "time this many steps instead of the fixed count (quick iterations; no LIGGGHTS)")
        ->check(CLI::PositiveNumber);
    dem->add_option("--repeat", o->repeat,
                    "runs of each code per workload, alternating tribo and LIGGGHTS; the fastest of each is reported "
                    "(the machine is shared: the best run is the one least disturbed)")
        ->check(CLI::Range(1, 20))
        ->capture_default_str();
    dem->add_option("--lanes", o->lanes, "SIMD path of the contact kernels: 0 the default (4 lanes, in AVX-512VL's 32 registers where present, else AVX2's), 2 SSE2, 4 AVX2, 8 AVX-512 (same results)")
        ->check(CLI::IsMember({0, 2, 4, 8}))
        ->capture_default_str();
    dem->callback([o, &ctx, &action] {
        action = [o, &ctx] { bench::run_bench_dem(ctx, *o); };
    });

    auto so = std::make_shared<bench::BenchScaleOptions>();
    CLI::App* scale = bench->add_subcommand(
        "scale", "cost over size: our engine's dense bed at 3e3, 3e4, 1e5 particles; the large case on LIGGGHTS on 1 rank "
                 "and, under mpiexec -n 2, on 2 ranks (efficiency, memory)");
    scale->add_option("--steps", so->steps, "timed steps of each workload")->check(CLI::PositiveNumber)->capture_default_str();
    scale->add_option("--case", so->large_case, "the LIGGGHTS workload (default: CASES/scale/large-column.toml)");
    scale->add_flag("--no-liggghts", so->no_liggghts, "our engine only");
    scale->add_flag("--quiet", so->quiet, "no progress on stderr");
    scale->callback([so, &ctx, &action] {
        action = [so, &ctx] { bench::run_bench_scale(ctx, *so); };
    });
}

}  // namespace tribo::app
