#include "app/cli_verify.h"

#include "app/collision_setup.h"
#include "app/verify_tables.h"
#include "cases/input_error.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

namespace tribo::app {

namespace {

struct VerifyOptions {
    CollisionChoice collision;
    double restitution = std::numeric_limits<double>::quiet_NaN();  // NaN: from the materials file
    double friction = std::numeric_limits<double>::quiet_NaN();
    double dt_s = 0.0;
    double dt0_s = 0.0;
    int levels = 7;
    double phase = 0.5;
    std::string csv;
    TimestepSettings timestep;
    double timestep_radius_mm = 0.794;
    verify::ApparatusSettings apparatus;
};

void add_collision_options(CLI::App* cmd, VerifyOptions& o, bool oblique) {
    CollisionChoice& c = o.collision;
    cmd->add_option("--particle", c.particle, "particle material: a name from the materials file, or Y=..,nu=..,rho=.. (SI)")
        ->capture_default_str();
    cmd->add_option("--radius-mm", c.radius_mm, "particle radius [mm]")->capture_default_str();
    cmd->add_option("--wall", c.wall, "wall material (name, 'rigid', or Y=..,nu=..) for a particle-wall impact")
        ->capture_default_str();
    cmd->add_option("--partner", c.partner, "second sphere's material: makes the impact particle-particle");
    cmd->add_option("--partner-radius-mm", c.partner_radius_mm, "second sphere's radius [mm] (default: --radius-mm)");
    cmd->add_option("--restitution", o.restitution, "normal restitution e (default: the pair's value in the materials file)");
    cmd->add_option("--friction", o.friction, "friction coefficient mu (default: the pair's value)");
    cmd->add_option("--speed-m-s", c.speed_m_s, "impact speed [m/s]")->capture_default_str();
    if (oblique) cmd->add_option("--angle-deg", c.angle_deg, "incidence angle from the normal [deg]")->capture_default_str();
    cmd->add_option("--shear-dashpot", c.shear_dashpot, "when Eq. 9 acts: sticking (default), slipping, always, never")
        ->capture_default_str();
    cmd->add_option("--dashpot", c.dashpot_velocity, "dashpot velocity in the stepper: full-step (default) or half-step")
        ->capture_default_str();
    cmd->add_flag("--no-tension", c.no_tension, "end the contact where the normal force reaches zero");
}

void add_csv_option(CLI::App* cmd, VerifyOptions& o) {
    cmd->add_option("--csv", o.csv, "also write the numbers to this CSV file");
}

CollisionChoice resolved(const VerifyOptions& o) {
    CollisionChoice c = o.collision;
    if (!std::isnan(o.restitution)) c.restitution = o.restitution;
    if (!std::isnan(o.friction)) c.friction = o.friction;
    return c;
}

void emit(const std::vector<Table>& tables, const std::string& csv) {
    for (const Table& t : tables) std::cout << print(t) << "\n";
    if (!csv.empty()) {
        // The last table holds the numbers the command is about.
        CsvTable out = tables.back().csv;
        out.comment = tables.back().title;
        write_file_atomically(csv, out.str());
        std::cout << "wrote " << csv << "\n";
    }
}

}  // namespace

void add_verify_commands(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    CLI::App* verify = app.add_subcommand("verify", "single-contact checks of the Hertz-Mindlin core: CVODE against the DEM stepper");
    verify->require_subcommand(1);

    // `normal` and `oblique`: one collision, CVODE beside the stepper; they differ in their table.
    using ImpactTable = Table (*)(const verify::StepperCollisionInput&, double);
    auto add_impact = [&](const char* name, const char* help, bool oblique, ImpactTable table) {
        auto o = std::make_shared<VerifyOptions>();
        if (oblique) o->collision.angle_deg = 45.0;
        CLI::App* cmd = verify->add_subcommand(name, help);
        add_collision_options(cmd, *o, oblique);
        cmd->add_option("--dt-s", o->dt_s, "stepper time step [s] (default: the largest safe dt)");
        add_csv_option(cmd, *o);
        cmd->callback([o, &ctx, &action, table] {
            action = [o, &ctx, table] {
                const auto lib = cases::MaterialLibrary::load(ctx.materials_path());
                const CollisionChoice ch = resolved(*o);
                const auto c = make_collision(lib, ch);
                if (o->dt_s != 0.0) require_positive(o->dt_s, "--dt-s");
                std::cout << describe(ch) << "\n\n";
                emit({pair_parameters_table(c), table(c, o->dt_s)}, o->csv);
            };
        });
    };
    add_impact("normal", "normal impact: delta_max, F_max, t_c, e_n, dA (CVODE and stepper)", false, normal_table);
    add_impact("oblique", "oblique impact with stick/slip events: e_t, spin, rebound angle, dA", true, oblique_table);

    auto o = std::make_shared<VerifyOptions>();
    o->collision.radius_mm = 0.794;
    o->collision.speed_m_s = 2.0;
    CLI::App* conv = verify->add_subcommand("convergence", "errors of the DEM stepper against CVODE over successive halvings of dt");
    add_collision_options(conv, *o, true);
    conv->add_option("--dt0-s", o->dt0_s, "coarsest dt [s] (default: t_c / 10)");
    conv->add_option("--levels", o->levels, "number of halvings")->capture_default_str()->check(CLI::Range(2, 20));
    conv->add_option("--phase", o->phase, "first touch at phase * dt within the first step, in [0, 1)")->capture_default_str();
    add_csv_option(conv, *o);
    conv->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            const auto lib = cases::MaterialLibrary::load(ctx.materials_path());
            CollisionChoice ch = resolved(*o);
            if (!(o->phase >= 0.0 && o->phase < 1.0))
                throw InputError("command line", "--phase", std::to_string(o->phase), "must lie in [0, 1)");
            if (o->dt0_s != 0.0) require_positive(o->dt0_s, "--dt0-s");
            std::cout << describe(ch) << "\n\n";
            std::vector<Table> tables{pair_parameters_table(make_collision(lib, ch))};
            // Both dashpot velocities, the chosen one (--dashpot, whose numbers go to --csv) last.
            CollisionChoice other = ch;
            other.dashpot_velocity = ch.dashpot_velocity == "half-step" ? "full-step" : "half-step";
            tables.push_back(convergence_table(make_collision(lib, other), o->dt0_s, o->levels, o->phase));
            tables.push_back(convergence_table(make_collision(lib, ch), o->dt0_s, o->levels, o->phase));
            emit(tables, o->csv);
        };
    });
    o = std::make_shared<VerifyOptions>();
    CLI::App* ts = verify->add_subcommand("timestep", "largest dt keeping dA within 1% for every phase, per material");
    ts->add_option("--radius-mm", o->timestep_radius_mm, "particle radius [mm]")->capture_default_str();
    ts->add_option("--speed-m-s", o->timestep.speed_m_s, "impact speed [m/s]")->capture_default_str();
    ts->add_option("--tolerance", o->timestep.tolerance, "relative tolerance on the summed dA")->capture_default_str();
    ts->add_option("--materials-list", o->timestep.materials, "materials to tabulate")->capture_default_str();
    add_csv_option(ts, *o);
    ts->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            const auto lib = cases::MaterialLibrary::load(ctx.materials_path());
            require_positive(o->timestep_radius_mm, "--radius-mm");
            require_positive(o->timestep.speed_m_s, "--speed-m-s");
            require_positive(o->timestep.tolerance, "--tolerance");
            TimestepSettings s = o->timestep;
            s.radius_m = o->timestep_radius_mm * 1e-3;
            emit({timestep_table(lib, s)}, o->csv);
        };
    });

    o = std::make_shared<VerifyOptions>();
    CLI::App* app_cmd = verify->add_subcommand("apparatus", "the paper's single-contact apparatus and the kappa_c cross-check (Eq. 19)");
    app_cmd->add_option("--pp-drop-height-m", o->apparatus.pp_drop_height_m, "PP impactor drop height [m] (not published)")
        ->capture_default_str();
    app_cmd->add_option("--pp-angle-deg", o->apparatus.pp_impact_angle_deg, "PP impact angle from the normal [deg] (not published)")
        ->capture_default_str();
    app_cmd->add_option("--dt-s", o->apparatus.dt_s, "stepper dt [s] (default: the largest safe dt of each collision)");
    add_csv_option(app_cmd, *o);
    app_cmd->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            const auto lib = cases::MaterialLibrary::load(ctx.materials_path());
            require_positive(o->apparatus.pp_drop_height_m, "--pp-drop-height-m");
            if (!(o->apparatus.pp_impact_angle_deg >= 0.0 && o->apparatus.pp_impact_angle_deg < 90.0))
                throw InputError("command line", "--pp-angle-deg", std::to_string(o->apparatus.pp_impact_angle_deg),
                                 "must lie in [0, 90)");
            if (o->apparatus.dt_s != 0.0) require_positive(o->apparatus.dt_s, "--dt-s");
            const std::vector<std::string> mats{"PTFE", "PA66", "PVC"};
            Table t3 = table3_table(lib, ctx.paper_data("species_params.csv"), o->apparatus);
            Table rows = apparatus_rows_table(lib, mats, o->apparatus);
            emit({t3, rows}, o->csv);
        };
    });
}

}  // namespace tribo::app
