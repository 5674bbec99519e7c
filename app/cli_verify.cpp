#include "app/cli_verify.h"

#include "study/verification/verify_runs.h"

#include <array>
#include <map>
#include <memory>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

namespace {

struct VerifyOptions {
    CollisionChoice collision;
    double restitution = 0.0, friction = 0.0;  // used only if given (else the materials file's)
    CLI::Option* restitution_option = nullptr;
    CLI::Option* friction_option = nullptr;
    double normal_speed_m_s = 0.0;
    std::array<double, 2> particle_velocity{0.0, 0.0}, partner_velocity{0.0, 0.0};
    CLI::Option* normal_speed_option = nullptr;
    CLI::Option* particle_velocity_option = nullptr;
    CLI::Option* partner_velocity_option = nullptr;
    const CLI::App* command = nullptr;  // for the user's text of the given options
    double dt_s = 0.0;
    double dt0_s = 0.0;
    int levels = 7;
    double phase = 0.5;
    std::string csv;
    TimestepSettings timestep;
    double timestep_radius_mm = 0.794;
    verify::ApparatusSettings apparatus;
};

void add_model_options(CLI::App* cmd, CollisionChoice& c) {
    cmd->add_option("--shear-dashpot", c.shear_dashpot, "when Eq. 9 acts: sticking (default), slipping, always, never")
        ->capture_default_str();
    cmd->add_option("--dashpot", c.dashpot_velocity, "dashpot velocity in the stepper: full-step (default) or half-step")
        ->capture_default_str();
    cmd->add_flag("--no-tension", c.no_tension, "end the contact where the normal force reaches zero");
}

void add_collision_options(CLI::App* cmd, VerifyOptions& o, bool oblique) {
    CollisionChoice& c = o.collision;
    o.command = cmd;
    cmd->add_option("--particle", c.particle, "particle material: a name from the materials file, or Y=..,nu=..,rho=.. (SI)")
        ->capture_default_str();
    cmd->add_option("--radius-mm", c.radius_mm, "particle radius [mm], in [0.01, 1000]")->capture_default_str();
    cmd->add_option("--wall", c.wall, "wall material (name, 'rigid', or Y=..,nu=..) for a particle-wall impact")
        ->capture_default_str();
    cmd->add_option("--partner", c.partner, "second sphere's material: makes the impact particle-particle");
    cmd->add_option("--partner-radius-mm", c.partner_radius_mm, "second sphere's radius [mm], in [0.01, 1000] (default: --radius-mm; needs --partner)");
    o.restitution_option = cmd->add_option("--restitution", o.restitution,
                                           "normal restitution e in [0.01, 1] (default: the pair's value in the materials file)");
    o.friction_option = cmd->add_option("--friction", o.friction, "friction coefficient mu in [0, 10] (default: the pair's value)");
    // The relative velocity at first touch. Frame: the normal +z points from the partner (or wall)
    // to the particle, the tangent is +x, spins are about +y.
    CLI::Option* speed = cmd->add_option("--speed-m-s", c.speed_m_s, "impact speed [m/s] (with --angle-deg)")->capture_default_str();
    CLI::Option* angle = nullptr;
    if (oblique)
        angle = cmd->add_option("--angle-deg", c.angle_deg, "incidence angle from the normal [deg], in [0, 90)")
                    ->capture_default_str();
    if (!oblique) return add_model_options(cmd, c);
    o.normal_speed_option = cmd->add_option("--normal-speed-m-s", o.normal_speed_m_s,
                                            "approach speed along the normal [m/s] (instead of speed and angle)");
    CLI::Option* tangential = cmd->add_option("--tangential-speed-m-s", c.tangential_speed_m_s,
                                              "tangential speed of the particle's centre relative to the partner's, "
                                              "along +x [m/s] (with --normal-speed-m-s; default 0)");
    tangential->needs(o.normal_speed_option);
    o.particle_velocity_option = cmd->add_option("--particle-velocity-m-s", o.particle_velocity,
                                                 "particle velocity VX VZ [m/s] (per-body velocities, instead of "
                                                 "speeds; VZ < 0 approaches a partner at rest)");
    o.partner_velocity_option = cmd->add_option("--partner-velocity-m-s", o.partner_velocity,
                                                "partner sphere's velocity VX VZ [m/s] (default 0 0; not for a wall)");
    for (CLI::Option* per_body : {o.particle_velocity_option, o.partner_velocity_option}) {
        per_body->excludes(speed)->excludes(o.normal_speed_option)->excludes(tangential);
        if (angle) per_body->excludes(angle);
    }
    o.normal_speed_option->excludes(speed);
    if (angle) o.normal_speed_option->excludes(angle);
    cmd->add_option("--spin-rad-s", c.spin_rad_s,
                    "particle's initial spin about +y [rad/s] (positive moves its contact point along -x)")
        ->capture_default_str();
    cmd->add_option("--partner-spin-rad-s", c.partner_spin_rad_s, "partner sphere's initial spin about +y [rad/s]")
        ->capture_default_str();
    add_model_options(cmd, c);
}

void add_csv_option(CLI::App* cmd, VerifyOptions& o) {
    cmd->add_option("--csv", o.csv, "also write the numbers to this CSV file (in an existing folder)");
}

bool given(const CLI::Option* option) { return option && option->count() > 0; }

// The user's text of every option given to `command`, by option name, for messages.
std::map<std::string, std::string> given_text(const CLI::App* command) {
    std::map<std::string, std::string> out;
    if (command)
        for (const CLI::Option* option : command->get_options())
            if (option->count() > 0) {
                std::string text;
                for (const std::string& r : option->results()) text += (text.empty() ? "" : " ") + r;
                out[option->get_name()] = text;
            }
    return out;
}

CollisionChoice resolved(const VerifyOptions& o) {
    CollisionChoice c = o.collision;
    c.text = given_text(o.command);
    if (given(o.restitution_option)) c.restitution = o.restitution;
    if (given(o.friction_option)) c.friction = o.friction;
    if (given(o.normal_speed_option)) c.normal_speed_m_s = o.normal_speed_m_s;
    if (given(o.particle_velocity_option)) c.particle_velocity_m_s = o.particle_velocity;
    if (given(o.partner_velocity_option)) c.partner_velocity_m_s = o.partner_velocity;
    return c;
}

}  // namespace

void add_verify_commands(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    CLI::App* verify = app.add_subcommand("verify", "single-contact checks of the Hertz-Mindlin core: CVODE against the DEM stepper");
    verify->require_subcommand(1);

    // `normal` and `oblique`: one collision, CVODE beside the stepper; they differ in their table.
    auto add_impact = [&](const char* name, const char* help, bool oblique) {
        auto o = std::make_shared<VerifyOptions>();
        if (oblique) o->collision.angle_deg = 45.0;
        CLI::App* cmd = verify->add_subcommand(name, help);
        add_collision_options(cmd, *o, oblique);
        cmd->add_option("--dt-s", o->dt_s, "stepper time step [s] (default: the largest safe dt)");
        add_csv_option(cmd, *o);
        cmd->callback([o, &ctx, &action, oblique] {
            action = [o, &ctx, oblique] { run_verify_impact(ctx, resolved(*o), oblique, o->dt_s, o->csv); };
        });
    };
    add_impact("normal", "normal impact: delta_max, F_max, t_c, e_n, dA (CVODE and stepper)", false);
    add_impact("oblique", "oblique impact with stick/slip events: e_t, spin, rebound angle, dA", true);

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
        action = [o, &ctx] { run_verify_convergence(ctx, resolved(*o), o->dt0_s, o->levels, o->phase, o->csv); };
    });
    o = std::make_shared<VerifyOptions>();
    CLI::App* ts = verify->add_subcommand("timestep", "largest dt keeping dA within 1% for every phase, per material");
    ts->add_option("--radius-mm", o->timestep_radius_mm, "particle radius [mm]")->capture_default_str();
    ts->add_option("--speed-m-s", o->timestep.speed_m_s, "impact speed [m/s]")->capture_default_str();
    ts->add_option("--tolerance", o->timestep.tolerance, "relative tolerance on the summed dA, in [1e-6, 0.5]")->capture_default_str();
    ts->add_option("--materials-list", o->timestep.materials, "materials to tabulate")->capture_default_str();
    add_csv_option(ts, *o);
    ts->callback([o, ts, &ctx, &action] {
        action = [o, &ctx, text = given_text(ts)] { run_verify_timestep(ctx, o->timestep, o->timestep_radius_mm, o->csv, text); };
    });

    auto golden_dir = std::make_shared<std::string>();
    CLI::App* golden = verify->add_subcommand(
        "golden", "write the golden answers of verify normal and oblique (normal.out, oblique.out) into a folder");
    golden->add_option("--write", *golden_dir, "folder to write into (the repository keeps them in verify/golden)")
        ->required();
    golden->callback([golden_dir, &action] {
        action = [golden_dir] { write_verify_golden(*golden_dir); };
    });

    o = std::make_shared<VerifyOptions>();
    CLI::App* app_cmd = verify->add_subcommand("apparatus", "the paper's single-contact apparatus and the kappa_c cross-check (Eq. 19)");
    app_cmd->add_option("--pp-drop-height-m", o->apparatus.pp_drop_height_m, "PP impactor drop height [m] (not published)")
        ->capture_default_str();
    app_cmd->add_option("--pp-angle-deg", o->apparatus.pp_impact_angle_deg, "PP impact angle from the normal [deg] (not published)")
        ->capture_default_str();
    app_cmd->add_option("--dt-s", o->apparatus.dt_s, "stepper dt [s] (default: the largest safe dt of each collision)");
    add_csv_option(app_cmd, *o);
    app_cmd->callback([o, app_cmd, &ctx, &action] {
        action = [o, &ctx, text = given_text(app_cmd)] { run_verify_apparatus(ctx, o->apparatus, o->csv, text); };
    });
}

}  // namespace tribo::app
