#include "study/verification/verify_runs.h"

#include "input/csv_table.h"
#include "model/input_error.h"
#include "verify/golden.h"
#include "verify/validity.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>

namespace tribo::study {

namespace {

// Prints every table; the last one holds the numbers the command is about, and goes to csv.
void emit(const std::vector<io::Table>& tables, const std::string& csv) {
    for (const io::Table& t : tables) std::cout << io::print(t) << "\n";
    if (!csv.empty()) {
        io::CsvRows out = tables.back().csv_rows();
        out.comment = tables.back().title;
        io::write_file_atomically(csv, out.str());
        std::cout << "wrote " << csv << "\n";
    }
}

// The CSV is written after the tables are computed: a name that cannot be a file is refused first.
void check_csv(const std::string& csv) {
    if (csv.empty()) return;
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path p = csv;
    if (fs::is_directory(p, ec) || p.filename().empty())
        throw InputError("command line", "--csv", csv, "names a folder: give a file name, e.g. " + (p / "verify.csv").string());
    const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
    if (!fs::is_directory(folder, ec))
        throw InputError("command line", "--csv", csv, "its folder " + folder.string() + " does not exist");
}

const std::string cli = "command line";
}  // namespace

void run_verify_impact(const Context& ctx, const CollisionChoice& ch, bool oblique, double dt_s, const std::string& csv) {
    check_csv(csv);
    const auto lib = input::MaterialLibrary::load(ctx.materials_path());
    const auto c = make_collision(lib, ch);
    if (dt_s != 0.0) check_time_step(c, dt_s, "--dt-s", as_given(ch.text, "--dt-s", dt_s));
    const std::vector<io::Table> tables = naming_inputs(ch, [&] {
        return std::vector<io::Table>{pair_parameters_table(c), oblique ? oblique_table(c, dt_s) : normal_table(c, dt_s)};
    });
    std::cout << describe(ch) << "\n\n";
    emit(tables, csv);
}

void run_verify_convergence(const Context& ctx, const CollisionChoice& ch, double dt0_s, int levels, double phase,
                            const std::string& csv) {
    check_csv(csv);
    const auto lib = input::MaterialLibrary::load(ctx.materials_path());
    if (!(phase >= 0.0 && phase < 1.0))
        throw InputError(cli, "--phase", as_given(ch.text, "--phase", phase), "must lie in [0, 1)");
    const auto c = make_collision(lib, ch);
    if (dt0_s != 0.0) {
        const std::string given = as_given(ch.text, "--dt0-s", dt0_s);
        check_time_step(c, dt0_s, "--dt0-s", given);  // the coarsest and the finest level
        check_time_step(c, dt0_s / std::pow(2.0, levels - 1), "--dt0-s", given);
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

void run_verify_timestep(const Context& ctx, TimestepSettings s, double radius_mm, const std::string& csv,
                         const std::map<std::string, std::string>& text) {
    check_csv(csv);
    const auto lib = input::MaterialLibrary::load(ctx.materials_path());
    check_radius_mm(radius_mm, "--radius-mm", as_given(text, "--radius-mm", radius_mm));
    if (!(s.speed_m_s > 0.0) || std::isinf(s.speed_m_s))
        throw InputError(cli, "--speed-m-s", as_given(text, "--speed-m-s", s.speed_m_s), "must be positive and finite");
    // The relative error on the summed dA: above 0.5 it bounds nothing; below 1e-6 it is below the
    // CVODE reference's own resolution of an overlap (1e-6 relative at the smallest allowed one,
    // verify/validity.h), and the dt search (4e5 steps per contact at 1e-6, 24 phases) runs for
    // minutes instead of seconds.
    if (!(s.tolerance >= 1e-6 && s.tolerance <= 0.5))
        throw InputError(cli, "--tolerance", as_given(text, "--tolerance", s.tolerance),
                         "must lie in [1e-6, 0.5] (a relative error on the summed contact area; below 1e-6 it is "
                         "under the CVODE reference's own accuracy)");
    if (s.materials.empty()) throw InputError(cli, "--materials-list", "", "names no material");
    for (const std::string& m : s.materials) {
        if (!lib.has_material(m)) {
            std::string known;
            for (const auto& [k, v] : lib.materials()) known += (known.empty() ? "" : ", ") + k;
            throw InputError(cli, "--materials-list", m, "unknown material (known in " + lib.path() + ": " + known + ")");
        }
    }
    s.text = text;
    s.radius_m = radius_mm * 1e-3;
    emit({timestep_table(lib, s)}, csv);
}

void run_verify_apparatus(const Context& ctx, const verify::ApparatusSettings& a, const std::string& csv,
                          const std::map<std::string, std::string>& text) {
    check_csv(csv);
    const auto lib = input::MaterialLibrary::load(ctx.materials_path());
    const std::string height = as_given(text, "--pp-drop-height-m", a.pp_drop_height_m);
    if (!(a.pp_drop_height_m > 0.0) || std::isinf(a.pp_drop_height_m))
        throw InputError(cli, "--pp-drop-height-m", height, "must be positive and finite");
    // The apparatus drops from centimetres; 10 m is an impact at 14 m/s, far above it and still
    // inside the overlap range of verify/validity.h for these polymers.
    if (!(a.pp_drop_height_m <= 10.0)) throw InputError(cli, "--pp-drop-height-m", height, "must be at most 10 m");
    if (!(a.pp_impact_angle_deg >= 0.0 && a.pp_impact_angle_deg < 90.0))
        throw InputError(cli, "--pp-angle-deg", as_given(text, "--pp-angle-deg", a.pp_impact_angle_deg), "must lie in [0, 90)");
    const std::string dt = as_given(text, "--dt-s", a.dt_s);
    if (a.dt_s != 0.0 && (!(a.dt_s > 0.0) || std::isinf(a.dt_s))) throw InputError(cli, "--dt-s", dt, "must be positive and finite");
    const std::vector<std::string> mats{"PTFE", "PA66", "PVC"};
    // Every collision of both tables, checked before any is run; the PW drops are the published
    // apparatus, so a PP drop's problem is the drop height's.
    struct Drop {
        std::string material;
        bool pp, stepper;  // a PP drop (its height is --pp-drop-height-m); run by the stepper too (at --dt-s)
        verify::StepperCollisionInput c;
    };
    std::vector<Drop> drops;
    for (const std::string& m : mats) {
        for (double r : a.pw_radii_m)
            drops.push_back({m, false, true, verify::wall_drop_collision(lib, {m, "Aluminium", r, a.pw_drop_height_m, a.pw_plate_angle_deg}, a)});
        drops.push_back({m, true, true, verify::particle_impact_collision(
                                            lib, {m, m, a.impactor_radius_m, a.target_radius_m, a.pp_drop_height_m, a.pp_impact_angle_deg}, a)});
    }
    const input::CsvTable table3 = input::CsvTable::load(ctx.paper_data("species_params.csv"));
    for (std::size_t k = 0; k < table3.rows(); ++k) {
        const std::string m = table3.text(k, "material");
        const double r = table3.number(k, "radius_mm") * 1e-3;
        drops.push_back({m, true, false, verify::particle_impact_collision(lib, {m, m, r, r, a.pp_drop_height_m, a.pp_impact_angle_deg}, a)});
    }
    for (const Drop& d : drops) {
        if (const auto p = verify::collision_problem(d.c)) {
            if (d.pp) throw InputError(cli, "--pp-drop-height-m", height, p->problem);
            throw InputError(lib.path(), "material." + d.material, d.material, "the published PW drop: " + p->problem);
        }
        if (d.stepper && a.dt_s != 0.0) check_time_step(d.c, a.dt_s, "--dt-s", dt);
    }
    emit({table3_table(lib, ctx.paper_data("species_params.csv"), a), apparatus_rows_table(lib, mats, a)}, csv);
}

void write_verify_golden(const std::string& folder) {
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw InputError(cli, "--write", folder, "is not an existing folder");
    for (const bool oblique : {false, true}) {
        const std::string path = folder + (oblique ? "/oblique.out" : "/normal.out");
        io::write_file_atomically(path, verify::golden_file_text(oblique));
        std::cout << "wrote " << path << "\n";
    }
}

}  // namespace tribo::study
