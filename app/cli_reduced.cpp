#include "app/cli_reduced.h"
#include "input/dem_case.h"
#include "study/core/samples.h"

#include "input/toml_lines.h"

#include "input/csv_formats.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "model/input_error.h"
#include "study/campaigns/reduced_all.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

namespace {
struct Options {
    std::string case_file, out;
    ReducedAllOptions r;
    bool all = false;
};

std::string resolved(const Options& o, const Context& ctx) {
    return input::TomlLines()
        .comment("resolved configuration of this result")
        .add("program", "tribo")
        .add("version", TRIBO_VERSION)
        .add("command_line", ctx.command_line)
        .add("dem", o.r.dem_dir)
        .add("seed", o.r.seed)
        .add("replicates", o.r.replicates)
        .add("interval_draws", o.r.interval_draws)
        .add("grid_points", o.r.grid_points)
        .str();
}

io::Table sample_table(const SampleSurrogate& s, int replicates) {
    io::Table t;
    t.title = fmt::format("Bulk charge at the exit of {}: population balance ({} replicates, +- standard error) beside the "
                          "DEM run in {} and the experiment",
                          s.c.name, replicates, s.dem_dir);
    const io::Format e6 = io::spec_format("{:.6e}");
    t.columns = {io::Column("set", "set"),
                 io::Column("", "population balance [C]").text_only(),
                 io::Column("population_mean_C", "", e6).csv_only(),
                 io::Column("population_se_C", "", e6).csv_only(),
                 io::Column("moments_C", "moment equations [C]", e6, io::sci_format(4)),
                 io::Column("dem_C", "DEM [C]", e6, io::sci_format(4)),
                 io::Column("", "difference / sigma").text_only(),
                 io::Column("", "experiment [C]").text_only()};
    const std::string e = s.experiment.has ? fmt::format("{:.3e} +- {:.2e}", s.experiment.value_C, s.experiment.ci95_C) : "not published";
    for (std::size_t k = 0; k < s.prediction.sets.size(); ++k) {
        const auto& set = s.prediction.sets[k];
        const double dem_value = s.dem.of(set.channel);
        const double sigma = std::hypot(set.bulk_se_C, set.bulk_sd_C);
        t.add({set.channel, io::sci(set.bulk_mean_C, 4) + " +- " + io::sci(set.bulk_se_C, 2), set.bulk_mean_C, set.bulk_se_C,
               s.moments_bulk_C.at(k), dem_value, sigma > 0 ? io::fixed((set.bulk_mean_C - dem_value) / sigma, 1) : "-", e});
    }
    t.notes.push_back("sigma = sqrt(SE^2 + SD^2): the Monte Carlo standard error and one replicate's spread (the DEM value is one "
                      "run, and the surrogate is driven by that run's statistics: an in-sample check).");
    if (s.interval.draws > 0)
        t.notes.push_back(fmt::format("95% prediction interval with the parameters drawn within their confidence intervals "
                                      "({} draws): [{}, {}] C, median {} C.",
                                      s.interval.draws, io::sci(s.interval.low_C, 3), io::sci(s.interval.high_C, 3), io::sci(s.interval.median_C, 3)));
    for (std::size_t sp = 0; sp < s.c.species.size(); ++sp) {
        const auto& avg = s.prediction.sets[s.prediction.sets.size() / 2];
        const auto& q = avg.exit_quantile_C[sp];
        t.notes.push_back(fmt::format("{} exit charge ({} set): mean {} C; 5/25/50/75/95% quantiles {} / {} / {} / {} / {} C.",
                                      s.c.species[sp].name, avg.channel, io::sci(avg.exit_mean_C[sp], 3), io::sci(q[0], 3), io::sci(q[1], 3),
                                      io::sci(q[2], 3), io::sci(q[3], 3), io::sci(q[4], 3)));
    }
    return t;
}
}  // namespace

void add_reduced_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("reduced", "population balance from a DEM run's contact statistics, beside the DEM and the experiment");
    cmd->add_option("case", o->case_file, "the sample's case file (species, parameters)");
    cmd->add_option("--dem", o->r.dem_dir, "the DEM result folder of that case (with --all: the folder of tribo dem --all); "
                                           "default: the shipped results in CASES/dem-results/samples");
    cmd->add_flag("--all", o->all, "every sample, beside the DEM, and the linear-combination predictor for the mixtures");
    cmd->add_option("--out", o->out, "result folder for the CSVs (bulk, bands, intervals) and the resolved configuration");
    cmd->add_option("--seed", o->r.seed, "first seed of the Monte Carlo replicates")->capture_default_str();
    cmd->add_option("--replicates", o->r.replicates, "Monte Carlo replicates (for the standard error)")
        ->capture_default_str()
        ->check(CLI::Range(2, 10000));
    cmd->add_option("--interval-draws", o->r.interval_draws, "parameter draws of the prediction interval (0: none)")
        ->capture_default_str()
        ->check(CLI::Range(0, 100000));
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            o->r.cases_dir = ctx.cases_dir;
            const bool shipped = o->r.dem_dir.empty();
            if (shipped) o->r.dem_dir = ctx.cases_dir + "/dem-results/samples";
            std::unique_ptr<io::StagedDirectory> dir;
            if (!o->out.empty()) dir = std::make_unique<io::StagedDirectory>(o->out, replace_policy(ctx));
            if (o->all) {
                const ReducedAllResult r = reduced_all(o->r);
                std::cout << io::print(r.surrogate) << "\n" << io::print(r.interval) << "\n" << io::print(r.assumptions) << "\n" << io::print(r.predictor);
                std::cout << "Speed against the DEM: tribo bench reduced.\n";
                if (dir) {
                    dir->write("surrogate.csv", r.surrogate.csv_rows().str());
                    dir->write("interval.csv", r.interval.csv_rows().str());
                    dir->write("assumptions.csv", r.assumptions.csv_rows().str());
                    dir->write("predictor.csv", r.predictor.csv_rows().str());
                    dir->write("exit_charges.csv", exit_distribution_csv(r.samples).str());
                    for (const auto& s : r.samples) dir->write("bands-" + s.c.name + ".csv", bands_csv(s).str());
                }
            } else {
                if (o->case_file.empty()) throw InputError("command line", "case", "", "give a case file (or --all)");
                const auto t0 = std::chrono::steady_clock::now();
                const input::CsvTable exp = input::load_experiments(ctx.cases_dir + "/paper/experiments.csv");
                const model::DemCase c = input::load_dem_case(o->case_file, ctx.materials_default());
                if (shipped) o->r.dem_dir += "/" + sample_folder_name(c);
                const SampleSurrogate s = reduce_sample(c, o->r.dem_dir, exp, o->r);
                io::Table t = sample_table(s, o->r.replicates);
                t.notes.push_back(fmt::format("Wall time {:.3f} s (reading, {} replicates of 3 sets, {} interval draws).",
                                              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                                              o->r.replicates, o->r.interval_draws));
                std::cout << io::print(t);
                if (dir) {
                    dir->write("bulk.csv", t.csv_rows().str());
                    dir->write("bands.csv", bands_csv(s).str());
                    dir->write("exit_charges.csv", exit_distribution_csv({s}).str());
                }
            }
            if (dir) {
                dir->write("run.toml", resolved(*o, ctx));
                dir->commit();
                std::cout << "wrote " << dir->final_path().string() << "\n";
            }
        };
    });
}

}  // namespace tribo::app
