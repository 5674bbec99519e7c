#include "study/verify_runs.h"

#include "model/input_error.h"
#include "verify/golden.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

namespace tribo::study {

namespace {

// Prints every table; the last one holds the numbers the command is about, and goes to csv.
void emit(const std::vector<io::Table>& tables, const std::string& csv) {
    for (const io::Table& t : tables) std::cout << io::print(t) << "\n";
    if (!csv.empty()) {
        io::CsvRows out = tables.back().csv;
        out.comment = tables.back().title;
        io::write_file_atomically(csv, out.str());
        std::cout << "wrote " << csv << "\n";
    }
}

}  // namespace

void run_verify_impact(const Context& ctx, const CollisionChoice& ch, bool oblique, double dt_s, const std::string& csv) {
    const auto lib = cases::MaterialLibrary::load(ctx.materials_path());
    const auto c = make_collision(lib, ch);
    if (dt_s != 0.0) check_time_step(c, dt_s, "--dt-s");
    const std::vector<io::Table> tables = naming_inputs(ch, [&] {
        return std::vector<io::Table>{pair_parameters_table(c), oblique ? oblique_table(c, dt_s) : normal_table(c, dt_s)};
    });
    std::cout << describe(ch) << "\n\n";
    emit(tables, csv);
}

void run_verify_convergence(const Context& ctx, const CollisionChoice& ch, double dt0_s, int levels, double phase,
                            const std::string& csv) {
    const auto lib = cases::MaterialLibrary::load(ctx.materials_path());
    if (!(phase >= 0.0 && phase < 1.0)) throw InputError("command line", "--phase", std::to_string(phase), "must lie in [0, 1)");
    const auto c = make_collision(lib, ch);
    if (dt0_s != 0.0) {
        check_time_step(c, dt0_s, "--dt0-s");  // the coarsest and the finest level
        check_time_step(c, dt0_s / std::pow(2.0, levels - 1), "--dt0-s");
    }
    std::vector<io::Table> tables = naming_inputs(ch, [&] {
        std::vector<io::Table> t{pair_parameters_table(c)};
        CollisionChoice other = ch;
        other.dashpot_velocity = ch.dashpot_velocity == "half-step" ? "full-step" : "half-step";
        t.push_back(convergence_table(make_collision(lib, other), dt0_s, levels, phase));
        t.push_back(convergence_table(c, dt0_s, levels, phase));
        return t;
    });
    std::cout << describe(ch) << "\n\n";
    emit(tables, csv);
}

void run_verify_timestep(const Context& ctx, TimestepSettings s, double radius_mm, const std::string& csv) {
    const auto lib = cases::MaterialLibrary::load(ctx.materials_path());
    require_positive(radius_mm, "--radius-mm");
    require_positive(s.speed_m_s, "--speed-m-s");
    require_positive(s.tolerance, "--tolerance");
    s.radius_m = radius_mm * 1e-3;
    emit({timestep_table(lib, s)}, csv);
}

void run_verify_apparatus(const Context& ctx, const verify::ApparatusSettings& a, const std::string& csv) {
    const auto lib = cases::MaterialLibrary::load(ctx.materials_path());
    require_positive(a.pp_drop_height_m, "--pp-drop-height-m");
    // The apparatus drops from centimetres; 10 m is an impact at 14 m/s, far above it and still
    // inside the overlap range of verify/validity.h for these polymers.
    if (!(a.pp_drop_height_m <= 10.0))
        throw InputError("command line", "--pp-drop-height-m", fmt::format("{}", a.pp_drop_height_m), "must be at most 10 m");
    if (!(a.pp_impact_angle_deg >= 0.0 && a.pp_impact_angle_deg < 90.0))
        throw InputError("command line", "--pp-angle-deg", fmt::format("{}", a.pp_impact_angle_deg), "must lie in [0, 90)");
    if (a.dt_s != 0.0) require_positive(a.dt_s, "--dt-s");
    const std::vector<std::string> mats{"PTFE", "PA66", "PVC"};
    emit({table3_table(lib, ctx.paper_data("species_params.csv"), a), apparatus_rows_table(lib, mats, a)}, csv);
}

void write_verify_golden(const std::string& folder) {
    for (const bool oblique : {false, true}) {
        const std::string path = folder + (oblique ? "/oblique.out" : "/normal.out");
        io::write_file_atomically(path, verify::golden_file_text(oblique));
        std::cout << "wrote " << path << "\n";
    }
}

}  // namespace tribo::study
