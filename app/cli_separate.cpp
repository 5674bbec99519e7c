#include "app/cli_separate.h"

#include "input/separator_file.h"
#include "input/toml_lines.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "study/design/separation.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace tribo::app {

using namespace tribo::study;

void add_separate_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    struct Options {
        std::string case_file, dem_dir, separator_file, out;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("separate", "a DEM result's particles through a free-fall separator: the bin of each, "
                                                   "grade and recovery per species");
    cmd->add_option("case", o->case_file, "the case of the DEM run, e.g. cases/samples/msss-ptfe-pa66.toml")->required();
    cmd->add_option("--dem", o->dem_dir, "its DEM result folder with charges (tribo dem CASE --out DIR), e.g. "
                                         "cases/dem-results/samples/msss-ptfe-pa66-baffle")
        ->required();
    cmd->add_option("--separator", o->separator_file, "the separator file, e.g. cases/separator/bench-plates.toml")->required();
    cmd->add_option("--out", o->out, "result folder for landings.csv, grade_recovery.csv, bins.csv and run.toml");
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            const model::SeparatorSpec s = input::load_separator(o->separator_file);
            // The destination is claimed before the work, so that a second writer is refused at once.
            std::unique_ptr<io::StagedDirectory> dir;
            if (!o->out.empty()) dir = std::make_unique<io::StagedDirectory>(o->out, replace_policy(ctx));
            const SeparationResult r = separate_dem_result(ctx, o->case_file, o->dem_dir, s);
            std::cout << io::print(r.grade_recovery);
            if (!dir) return;
            dir->write("landings.csv", r.landings.csv_rows().str());
            dir->write("grade_recovery.csv", r.grade_recovery.csv_rows().str());
            dir->write("grade_recovery.txt", io::print(r.grade_recovery));
            dir->write("bins.csv", r.bins.csv_rows().str());
            std::vector<double> edges_mm;
            for (const double e : s.bin_edges_m) edges_mm.push_back(e * 1e3);
            dir->write("run.toml", input::TomlLines()
                                       .comment("resolved configuration (SI units but where named)")
                                       .add("program", "tribo")
                                       .add("command_line", ctx.command_line)
                                       .add("case", o->case_file)
                                       .add("dem", o->dem_dir)
                                       .add("separator", o->separator_file)
                                       .add("voltage_V", s.voltage_V)
                                       .add("gap_m", s.gap_m)
                                       .add("length_m", s.length_m)
                                       .add("drop_to_bins_m", s.drop_to_bins_m)
                                       .add("bin_edges_mm", edges_mm)
                                       .add("inlet_speed_m_s", s.inlet_speed_m_s)
                                       .add("inlet_width_m", s.inlet_width_m)
                                       .add("seed", static_cast<long long>(s.seed))
                                       .add("drag", s.drag)
                                       .add("air_viscosity_Pa_s", s.air_viscosity_Pa_s)
                                       .add("air_density_kg_m3", s.air_density_kg_m3)
                                       .add("particles", r.particles)
                                       .str());
            dir->commit();
            std::cout << "wrote " << dir->final_path().string() << "\n";
        };
    });
}

}  // namespace tribo::app
