#include "app/cli_calibrate.h"

#include "input/material_library.h"
#include "input/toml_lines.h"
#include "model/input_error.h"
#include "study/calibration/area_consistent_kappa_tables.h"
#include "study/calibration/calibrate_tables.h"
#include "study/calibration/single_contact.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

namespace {

struct KappaOptions {
    std::string single_contact;
    bool area_consistent = false;
    double wall_area_ratio = 1.0;
    std::string out;
    verify::ApparatusSettings apparatus;
};

void check_apparatus(const verify::ApparatusSettings& a) {
    // The apparatus drops from centimetres; 10 m is an impact at 14 m/s, far above it and still
    // inside the overlap range of verify/validity.h for these polymers.
    if (!(a.pp_drop_height_m > 0.0 && a.pp_drop_height_m <= 10.0))
        throw InputError("command line", "--pp-drop-height-m", fmt::format("{}", a.pp_drop_height_m), "must lie in (0, 10] m");
    if (!(a.pp_impact_angle_deg >= 0.0 && a.pp_impact_angle_deg < 90.0))
        throw InputError("command line", "--pp-angle-deg", fmt::format("{}", a.pp_impact_angle_deg), "must lie in [0, 90)");
    if (!(a.dt_s >= 0.0 && std::isfinite(a.dt_s)))
        throw InputError("command line", "--dt-s", fmt::format("{}", a.dt_s), "must be > 0 (or 0: the largest safe dt)");
}

// The result folder: every file staged, then renamed into place together with run.toml.
void write_out(const Context& ctx, const KappaOptions& o, const std::vector<std::pair<std::string, std::string>>& files,
               const std::string& input) {
    io::StagedDirectory dir(o.out, replace_policy(ctx));
    for (const auto& [file, text] : files) dir.write(file, text);
    input::TomlLines run;
    run.comment("resolved configuration")
        .add("program", "tribo")
        .add("version", program_version())
        .add("command_line", ctx.command_line)
        .add("materials", ctx.materials_path())
        .add("input", input)
        .add("pp_drop_height_m", o.apparatus.pp_drop_height_m)
        .add("pp_impact_angle_deg", o.apparatus.pp_impact_angle_deg);
    if (o.area_consistent) run.add("wall_area_ratio", o.wall_area_ratio);
    else run.add("stepper_dt_s", o.apparatus.dt_s).comment("stepper_dt_s = 0: the largest safe dt of each collision");
    dir.write("run.toml", run.str());
    dir.commit();
    std::cout << "wrote " << dir.final_path().string() << "\n";
}

void run_single_contact(const Context& ctx, const KappaOptions& o, const std::string& saturation) {
    check_apparatus(o.apparatus);
    const auto lib = input::MaterialLibrary::load(ctx.materials_path());
    SingleContactOptions so;
    so.saturation_csv = saturation.empty() ? ctx.paper_data("saturation_charge.csv") : saturation;
    so.apparatus = o.apparatus;
    const SingleContactCalibration cal = calibrate_single_contact(lib, o.single_contact, so);
    for (const io::Table& t : cal.tables) std::cout << io::print(t) << "\n";
    if (o.out.empty()) return;
    write_out(ctx, o,
              {{"single_contact_fits.csv", cal.tables[0].csv_rows().str()},
               {"species_params.csv", cal.tables[1].csv_rows().str()},
               {"pair_params.csv", cal.tables[2].csv_rows().str()}},
              o.single_contact);
}

void run_area_consistent(const Context& ctx, const KappaOptions& o) {
    check_apparatus(o.apparatus);
    // A declared ratio of two areas of the same collision under two Hertz models: a factor of 100
    // either way is far beyond the 2.5-4.3 seen for particle-particle contacts.
    if (!(o.wall_area_ratio >= 0.01 && o.wall_area_ratio <= 100.0))
        throw InputError("command line", "--wall-area-ratio", fmt::format("{}", o.wall_area_ratio), "must lie in [0.01, 100]");
    const auto lib = input::MaterialLibrary::load(ctx.materials_path());
    const AreaConsistentTables t = area_consistent_tables(lib, ctx.paper_data("species_params.csv"),
                                                          ctx.paper_data("pair_params.csv"), o.wall_area_ratio, o.apparatus);
    for (const io::Table& x : t.tables) std::cout << io::print(x) << "\n";
    if (o.out.empty()) return;
    write_out(ctx, o,
              {{"species_params.csv", t.species_csv.str()},
               {"pair_params.csv", t.pair_csv.str()},
               {"area_consistent_species.csv", t.tables[0].csv_rows().str()},
               {"area_consistent_pairs.csv", t.tables[1].csv_rows().str()}},
              ctx.paper_data(""));
}

}  // namespace

void add_calibrate_command(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    struct Options {
        std::string saturation;
        std::vector<double> radii_mm{0.794, 1.59, 1.98};
        std::string wall_cup = "Aluminium";
        std::string csv;
    };
    auto o = std::make_shared<Options>();
    auto k = std::make_shared<KappaOptions>();
    CLI::App* cmd = app.add_subcommand("calibrate", "charging parameters from saturation data (Eqs. 13-15), beside the paper's tables");
    cmd->add_option("--saturation", o->saturation,
                    "your own saturation CSV (columns cup,particle,radius_mm,qsat_avg_C; two radii per pair)");
    cmd->add_option("--radii-mm", o->radii_mm, "radii to evaluate your fits at [mm]")->capture_default_str();
    cmd->add_option("--wall-cup", o->wall_cup, "cup material that stands for the charger wall (Eq. 13)")->capture_default_str();
    cmd->add_option("--csv", o->csv, "also write the last table's numbers to this CSV file");
    auto* single = cmd->add_option("--single-contact", k->single_contact,
                                   "kappa_c from your measured single-contact charge transfers (docs/formats.md) through "
                                   "this code's contact areas (Eqs. 16-19); q_sat left empty comes from --saturation "
                                   "(default: the paper's Table 1) by Eq. 15");
    auto* consistent = cmd->add_flag("--area-consistent", k->area_consistent,
                                     "the paper's Tables 3-6 with kappa_c rescaled to this code's contact areas");
    cmd->add_option("--wall-area-ratio", k->wall_area_ratio,
                    "with --area-consistent: dA_paper / dA_ours for wall contacts (declared; the paper gives no wall area)")
        ->capture_default_str()
        ->needs(consistent);
    single->excludes(consistent);
    cmd->add_option("--pp-drop-height-m", k->apparatus.pp_drop_height_m, "PP impactor drop height [m] (not published)")
        ->capture_default_str();
    cmd->add_option("--pp-angle-deg", k->apparatus.pp_impact_angle_deg, "PP impact angle from the vertical [deg] (not published)")
        ->capture_default_str();
    cmd->add_option("--dt-s", k->apparatus.dt_s, "DEM stepper dt of --single-contact [s] (default: the largest safe dt of each collision)");
    cmd->add_option("--out", k->out, "with --single-contact or --area-consistent: result folder for species_params.csv, "
                                     "pair_params.csv and the tables beside them");
    cmd->callback([o, k, &ctx, &action] {
        action = [o, k, &ctx] {
            if (!k->single_contact.empty()) return run_single_contact(ctx, *k, o->saturation);
            if (k->area_consistent) return run_area_consistent(ctx, *k);
            if (!k->out.empty())
                throw InputError("command line", "--out", k->out, "needs --single-contact or --area-consistent");
            if (!o->saturation.empty()) {
                std::vector<double> radii;
                for (double r : o->radii_mm) {
                    if (!(r > 0.0)) throw InputError("command line", "--radii-mm", fmt::format("{}", r), "must be positive");
                    radii.push_back(r * 1e-3);
                }
                const io::Table t = calibrate_user(o->saturation, radii, o->wall_cup);
                std::cout << io::print(t);
                if (!o->csv.empty()) io::write_file_atomically(o->csv, t.csv_rows().str());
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
            if (!o->csv.empty()) io::write_file_atomically(o->csv, cal.tables.back().csv_rows().str());
        };
    });
}

}  // namespace tribo::app
