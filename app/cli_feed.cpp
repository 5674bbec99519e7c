#include "app/cli_feed.h"

#include "input/toml_lines.h"

#include "io/result_folder.h"
#include "io/table.h"
#include "study/campaigns/feed_study.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

void add_feed_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    struct Options {
        std::string case_file, out;
        FeedStudyOptions f;
    };
    auto o = std::make_shared<Options>();
    o->f.feeds_per_s = {10, 20, 30, 46, 60, 80, 107, 130, 160, 200};
    CLI::App* cmd = app.add_subcommand("feed", "bulk charge versus feed rate: the population balance on rates fitted to DEM runs at several feeds");
    cmd->add_option("case", o->case_file, "the sample's case file, e.g. cases/samples/ssss-ptfe-0.794.toml")->required();
    cmd->add_option("--dem", o->f.dem_dirs, "DEM result folders of that case at different feed rates "
                                            "(tribo dem CASE --feed-rate F --out DIR; shipped: cases/dem-results/feed/*)")
        ->required();
    cmd->add_option("--feeds", o->f.feeds_per_s, "feed rates to predict [particles/s]")->capture_default_str();
    cmd->add_option("--replicates", o->f.replicates, "Monte Carlo replicates")->capture_default_str()->check(CLI::Range(2, 10000));
    cmd->add_option("--seed", o->f.seed, "first seed")->capture_default_str();
    cmd->add_option("--out", o->out, "result folder for feed_runs.csv, feed_prediction.csv and run.toml");
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            o->f.cases_dir = ctx.cases_dir;
            o->f.materials = ctx.materials_default();
            const FeedStudyResult r = feed_study(o->case_file, o->f);
            std::cout << io::print(r.runs_table) << "\n" << io::print(r.fit_table) << "\n" << io::print(r.prediction_table);
            if (o->out.empty()) return;
            io::StagedDirectory dir(o->out, replace_policy(ctx));
            dir.write("feed_runs.csv", r.runs_table.csv_rows().str());
            dir.write("feed_prediction.csv", r.prediction_table.csv_rows().str());
            dir.write("run.toml", input::TomlLines()
                                      .comment("resolved configuration")
                                      .add("program", "tribo")
                                      .add("command_line", ctx.command_line)
                                      .add("case", o->case_file)
                                      .add("dem", o->f.dem_dirs)
                                      .add("seed", o->f.seed)
                                      .add("replicates", o->f.replicates)
                                      .str());
            dir.commit();
            std::cout << "wrote " << dir.final_path().string() << "\n";
        };
    });
}

}  // namespace tribo::app
