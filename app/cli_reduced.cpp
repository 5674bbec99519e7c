#include "app/cli_reduced.h"

#include "app/output.h"
#include "app/reduced_all.h"
#include "cases/csv_table.h"
#include "cases/input_error.h"
#include "dem/charging/charging_setup.h"
#include "reduced/dem_statistics.h"

#include <fmt/format.h>
#include <gsl/gsl_statistics_double.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

namespace tribo::app {

void add_reduced_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    struct Options {
        std::string case_file, dem_dir;
        long seed = 1;
        int replicates = 8;
        bool all = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("reduced", "population balance from a DEM run's contact statistics, beside the DEM and the experiment");
    cmd->add_option("case", o->case_file, "the sample's case file (species, parameters)");
    cmd->add_option("--dem", o->dem_dir, "the DEM result folder of that case (with --all: the folder of tribo dem --all)")
        ->required();
    cmd->add_flag("--all", o->all, "every sample, beside the DEM, and the linear-combination predictor for the mixtures");
    cmd->add_option("--seed", o->seed, "first seed of the Monte Carlo replicates")->capture_default_str();
    cmd->add_option("--replicates", o->replicates, "Monte Carlo replicates (for the standard error)")
        ->capture_default_str()
        ->check(CLI::Range(2, 10000));
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            if (o->all) {
                const ReducedAllResult r = reduced_all(ctx.cases_dir, o->dem_dir, o->replicates, o->seed);
                std::cout << print(r.surrogate) << "\n" << print(r.predictor);
                std::cout << fmt::format("Surrogate: {:.2f} s for {} samples x 3 sets (one replicate each, one thread); "
                                         "the DEM's recorded wall time for them: {:.1f} s; ratio {:.0f}.\n",
                                         r.surrogate_wall_s, r.samples, r.dem_wall_s, r.dem_wall_s / r.surrogate_wall_s);
                return;
            }
            if (o->case_file.empty()) throw InputError("command line", "case", "", "give a case file (or --all)");
            const auto t0 = std::chrono::steady_clock::now();
            const cases::DemCase c = cases::load_dem_case(o->case_file);
            if (!c.charging.enabled) throw InputError(c.path, "charging", "", "the case has no [charging] section");
            const auto channels = charging::load_channels(c);
            const reduced::PopulationInput in = reduced::read_dem_statistics(o->dem_dir, c);
            const reduced::DemBulk dem = reduced::read_dem_bulk(o->dem_dir);
            const cases::CsvTable exp = cases::CsvTable::load(ctx.cases_dir + "/paper/experiments.csv");
            std::string experiment = "not published";
            for (std::size_t k = 0; k < exp.rows(); ++k)
                if (exp.text(k, "case_id") == c.name && exp.text(k, "condition") == (c.charger.baffle ? "baffle" : "no-baffle"))
                    experiment = fmt::format("{:.3e} +- {:.2e}", exp.number(k, "bulk_charge_C"), exp.number(k, "ci95_C"));
            Table t;
            t.title = fmt::format("Bulk charge at the exit of {}: population balance ({} replicates, +- standard error) "
                                  "beside the DEM run in {} and the experiment",
                                  c.name, o->replicates, o->dem_dir);
            t.text.header = {"set", "population balance [C]", "DEM [C]", "difference / SE", "experiment [C]"};
            t.csv.columns = {"set", "population_mean_C", "population_se_C", "dem_C"};
            for (const auto& ch : channels) {
                std::vector<double> bulk;
                for (int r = 0; r < o->replicates; ++r) {
                    const auto res = reduced::run_population(in, ch, static_cast<std::uint64_t>(o->seed + r));
                    double sum = 0.0;
                    for (double q : res.exit_charge_C) sum += q;
                    bulk.push_back(sum);
                }
                const double mean = gsl_stats_mean(bulk.data(), 1, bulk.size());
                const double se = gsl_stats_sd(bulk.data(), 1, bulk.size()) / std::sqrt(double(bulk.size()));
                double dem_value = std::nan("");
                for (std::size_t k = 0; k < dem.channels.size(); ++k)
                    if (dem.channels[k] == ch.name) dem_value = dem.bulk_exit_C[k];
                t.text.rows.push_back({ch.name, sci(mean, 4) + " +- " + sci(se, 2), sci(dem_value, 4),
                                       se > 0 ? fixed((mean - dem_value) / se, 1) : "-", experiment});
                t.csv.rows.push_back({ch.name, fmt::format("{:.6e}", mean), fmt::format("{:.6e}", se),
                                      fmt::format("{:.6e}", dem_value)});
            }
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            t.notes.push_back(fmt::format("Wall time {:.2f} s for {} channels x {} replicates. The population balance draws "
                                          "residence times, event rates (per bin of time since entry) and dA from this "
                                          "DEM run; its partners are the particles inside at that moment.",
                                          wall, channels.size(), o->replicates));
            std::cout << print(t);
        };
    });
}

}  // namespace tribo::app
