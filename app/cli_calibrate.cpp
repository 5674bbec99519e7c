#include "app/cli_calibrate.h"

#include "study/calibrate_tables.h"
#include "model/input_error.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

void add_calibrate_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    struct Options {
        std::string saturation;
        std::vector<double> radii_mm{0.794, 1.59, 1.98};
        std::string wall_cup = "Aluminium";
        std::string csv;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("calibrate", "charging parameters from saturation data (Eqs. 13-15), beside the paper's tables");
    cmd->add_option("--saturation", o->saturation,
                    "your own saturation CSV (columns cup,particle,radius_mm,qsat_avg_C; two radii per pair)");
    cmd->add_option("--radii-mm", o->radii_mm, "radii to evaluate your fits at [mm]")->capture_default_str();
    cmd->add_option("--wall-cup", o->wall_cup, "cup material that stands for the charger wall (Eq. 13)")->capture_default_str();
    cmd->add_option("--csv", o->csv, "also write the last table's numbers to this CSV file");
    cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            if (!o->saturation.empty()) {
                std::vector<double> radii;
                for (double r : o->radii_mm) {
                    if (!(r > 0.0)) throw InputError("command line", "--radii-mm", fmt::format("{}", r), "must be positive");
                    radii.push_back(r * 1e-3);
                }
                const io::Table t = calibrate_user(o->saturation, radii, o->wall_cup);
                std::cout << io::print(t);
                if (!o->csv.empty()) io::write_file_atomically(o->csv, t.csv.str());
                return;
            }
            const Calibration cal = calibrate_paper(ctx.cases_dir + "/paper");
            for (const io::Table& t : cal.tables) std::cout << io::print(t) << "\n";
            int pass = 0;
            for (const auto& c : cal.checks) pass += c.passes() ? 1 : 0;
            std::cout << fmt::format("Checks: {} of {} within tolerance (Table 2 same-material and aluminium rows 2.5%, "
                                     "Table 3 Gamma_PW 3%, Table 4 Gamma_PP 5%).\n",
                                     pass, cal.checks.size());
            for (const auto& c : cal.checks)
                if (!c.passes()) std::cout << "  outside tolerance: " << c.what << fmt::format(" ({:.4f})\n", c.rel_diff);
            if (!o->csv.empty()) io::write_file_atomically(o->csv, cal.tables.back().csv.str());
        };
    });
}

}  // namespace tribo::app
