#include "study/verification/collision_setup.h"

#include "input/number_parse.h"

#include "dem/contact/options.h"
#include "dem/contact/pair_parameters.h"
#include "model/input_error.h"
#include "numerics/cvode_solver.h"
#include "verify/validity.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

namespace tribo::study {


using model::Material;

namespace {
const std::string cli = "command line";
std::string num(double v) { return fmt::format("{}", v); }

// The one strict reading of a number (input/number_parse.h): no hex, no trailing text; a
// rigid body's Y = inf stays expressible, the material checks then decide.
double parse_number(const std::string& text, const std::string& option) {
    const std::optional<double> v = input::parse_number(text);
    if (!v) throw InputError(cli, option, text, "is not a number");
    return *v;
}
}  // namespace

void require_positive(double value, const std::string& option) {
    if (!(value > 0.0) || std::isinf(value)) throw InputError(cli, option, num(value), "must be positive and finite");
}

std::string as_given(const std::map<std::string, std::string>& text, const std::string& option, double value) {
    const auto it = text.find(option);
    return it != text.end() ? it->second : num(value);
}

void check_radius_mm(double value, const std::string& option, const std::string& text) {
    if (!(value >= min_radius_mm && value <= max_radius_mm))
        throw InputError(cli, option, text,
                         fmt::format("must lie in [{}, {}] mm: below it adhesion and air drag, which the model leaves "
                                     "out, outweigh the contact; above it the body is no particle (a unit slip?)",
                                     min_radius_mm, max_radius_mm));
}

namespace {
// The user's text of an option if it was given, else the value as a number.
std::string shown(const CollisionChoice& c, const std::string& option, const std::string& value) {
    const auto it = c.text.find(option);
    return it != c.text.end() ? it->second : value;
}
std::string shown(const CollisionChoice& c, const std::string& option, double value) {
    return shown(c, option, num(value));
}
void require_finite(const CollisionChoice& c, double value, const std::string& option) {
    if (!std::isfinite(value)) throw InputError(cli, option, shown(c, option, value), "must be finite");
}
void require_positive(const CollisionChoice& c, double value, const std::string& option) {
    if (!(value > 0.0) || std::isinf(value))
        throw InputError(cli, option, shown(c, option, value), "must be positive and finite");
}
std::string pair_text(const std::array<double, 2>& v) { return num(v[0]) + " " + num(v[1]); }

// The option that set the normal approach speed, and its text: the bounds on the overlap are
// reported against it (the speed is the knob that moves delta_max most directly).
std::pair<std::string, std::string> speed_option(const CollisionChoice& c) {
    if (c.particle_velocity_m_s)
        return {"--particle-velocity-m-s", shown(c, "--particle-velocity-m-s", pair_text(*c.particle_velocity_m_s))};
    if (c.normal_speed_m_s) return {"--normal-speed-m-s", shown(c, "--normal-speed-m-s", *c.normal_speed_m_s)};
    return {"--speed-m-s", shown(c, "--speed-m-s", c.speed_m_s)};
}

std::pair<std::string, std::string> culprit_option(const CollisionChoice& c, verify::Culprit culprit) {
    using verify::Culprit;
    switch (culprit) {
        case Culprit::materials: return {c.particle_option, c.particle};
        case Culprit::radius: return {"--radius-mm", shown(c, "--radius-mm", c.radius_mm)};
        case Culprit::normal_speed: return speed_option(c);
        case Culprit::tangential_speed:
            // Only --normal-speed-m-s pairs with --tangential-speed-m-s; otherwise the speed (and
            // angle) or the per-body velocities set the tangential speed.
            return c.normal_speed_m_s && !c.particle_velocity_m_s && !c.partner_velocity_m_s
                       ? std::pair<std::string, std::string>{"--tangential-speed-m-s",
                                                             shown(c, "--tangential-speed-m-s", c.tangential_speed_m_s)}
                       : speed_option(c);
        case Culprit::spin: {
            // The sphere whose spin is out of range: the larger surface speed (or the non-finite spin).
            const double rj = c.partner_radius_mm > 0.0 ? c.partner_radius_mm : c.radius_mm;
            const bool partner = !c.partner.empty() && (!std::isfinite(c.partner_spin_rad_s) ||
                                                        (std::isfinite(c.spin_rad_s) && std::abs(c.partner_spin_rad_s) * rj >
                                                                                            std::abs(c.spin_rad_s) * c.radius_mm));
            if (partner) return {"--partner-spin-rad-s", shown(c, "--partner-spin-rad-s", c.partner_spin_rad_s)};
            return {"--spin-rad-s", shown(c, "--spin-rad-s", c.spin_rad_s)};
        }
        case Culprit::restitution: return {"--restitution", c.restitution ? shown(c, "--restitution", *c.restitution) : ""};
        case Culprit::friction: return {"--friction", c.friction ? shown(c, "--friction", *c.friction) : ""};
        case Culprit::time_step: return {"--dt-s", ""};
    }
    return {"collision", describe(c)};
}
}  // namespace

void check_time_step(const verify::StepperCollisionInput& c, double dt, const std::string& option, const std::string& text) {
    if (const auto p = verify::time_step_problem(c, dt))
        throw InputError(cli, option, text.empty() ? num(dt) : text, p->problem);
}

void rethrow_cvode_failure(const CollisionChoice& c) {
    try {
        throw;
    } catch (const numerics::CvodeFailure& e) {
        throw InputError(cli, "collision", describe(c),
                         std::string("CVODE could not integrate this collision; ") + e.what());
    }
}

Material resolve_material(const input::MaterialLibrary& lib, const std::string& spec, const std::string& option) {
    if (spec == "rigid") return model::rigid_material();
    if (spec.find('=') == std::string::npos) {
        if (!lib.has_material(spec)) {
            std::string known;
            for (const auto& [k, v] : lib.materials()) known += (known.empty() ? "" : ", ") + k;
            throw InputError(cli, option, spec, "unknown material (known in " + lib.path() + ": " + known +
                                                    "; or 'rigid', or inline Y=..,nu=..,rho=..)");
        }
        return lib.material(spec);
    }
    Material m;
    m.name = spec;
    bool has_y = false, has_nu = false, has_rho = false;
    std::stringstream ss(spec);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos) throw InputError(cli, option, spec, "expected KEY=VALUE items (Y, nu, rho)");
        const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
        const std::string where = option + " " + key;
        const double v = parse_number(value, where);
        if (key == "Y") m.youngs_modulus_Pa = v, has_y = true, input::check_youngs_modulus(v, cli, where);
        else if (key == "nu") m.poisson_ratio = v, has_nu = true, input::check_poisson_ratio(v, cli, where);
        else if (key == "rho") m.density_kg_m3 = v, has_rho = true, input::check_density(v, cli, where);
        else throw InputError(cli, option, key, "unknown key (expected Y [Pa], nu, rho [kg/m^3])");
    }
    if (!has_y || !has_nu) throw InputError(cli, option, spec, "an inline material needs Y and nu (and rho for a particle)");
    if (!has_rho) m.density_kg_m3 = std::numeric_limits<double>::quiet_NaN();
    return m;
}

contact::ContactOptions contact_options(const CollisionChoice& c) {
    contact::ContactOptions o;
    if (c.shear_dashpot == "sticking") o.shear_dashpot = contact::ShearDashpot::while_sticking;
    else if (c.shear_dashpot == "slipping") o.shear_dashpot = contact::ShearDashpot::while_slipping;
    else if (c.shear_dashpot == "always") o.shear_dashpot = contact::ShearDashpot::always;
    else if (c.shear_dashpot == "never") o.shear_dashpot = contact::ShearDashpot::never;
    else throw InputError(cli, "--shear-dashpot", c.shear_dashpot, "expected sticking, slipping, always or never");
    o.contact_end = c.no_tension ? contact::ContactEnd::no_tension : contact::ContactEnd::zero_overlap;
    return o;
}

contact::DashpotVelocity dashpot_velocity(const std::string& value, const std::string& option) {
    if (value == "half-step") return contact::DashpotVelocity::half_step;
    if (value == "full-step") return contact::DashpotVelocity::full_step_estimate;
    throw InputError(cli, option, value, "expected half-step or full-step");
}

verify::StepperCollisionInput make_collision(const input::MaterialLibrary& lib, const CollisionChoice& c) {
    check_radius_mm(c.radius_mm, "--radius-mm", shown(c, "--radius-mm", c.radius_mm));
    const bool pp = !c.partner.empty();
    // The relative velocity at first touch: per-body velocities, normal + tangential, or speed + angle.
    double normal = 0.0, tangential = 0.0;
    if (c.particle_velocity_m_s || c.partner_velocity_m_s) {
        if (c.partner_velocity_m_s && !pp)
            throw InputError(cli, "--partner-velocity-m-s", pair_text(*c.partner_velocity_m_s), "a wall does not move");
        const std::array<double, 2> vi = c.particle_velocity_m_s.value_or(std::array<double, 2>{0.0, 0.0});
        const std::array<double, 2> vj = c.partner_velocity_m_s.value_or(std::array<double, 2>{0.0, 0.0});
        for (double v : vi) require_finite(c, v, "--particle-velocity-m-s");
        for (double v : vj) require_finite(c, v, "--partner-velocity-m-s");
        tangential = vi[0] - vj[0];
        normal = -(vi[1] - vj[1]);
        if (!(normal > 0.0))
            throw InputError(cli, c.particle_velocity_m_s ? "--particle-velocity-m-s" : "--partner-velocity-m-s",
                             pair_text(c.particle_velocity_m_s ? vi : vj),
                             "the particle must approach the partner: its z velocity relative to the partner's must be "
                             "negative (the normal +z points from the partner to the particle)");
    } else if (c.normal_speed_m_s) {
        require_positive(c, *c.normal_speed_m_s, "--normal-speed-m-s");
        require_finite(c, c.tangential_speed_m_s, "--tangential-speed-m-s");
        normal = *c.normal_speed_m_s;
        tangential = c.tangential_speed_m_s;
    } else {
        require_positive(c, c.speed_m_s, "--speed-m-s");
        if (!(c.angle_deg >= 0.0 && c.angle_deg < 90.0))
            throw InputError(cli, "--angle-deg", shown(c, "--angle-deg", c.angle_deg), "must lie in [0, 90) degrees from the normal");
        const double th = c.angle_deg * std::numbers::pi / 180.0;
        normal = c.speed_m_s * std::cos(th);
        tangential = c.speed_m_s * std::sin(th);
    }
    require_finite(c, c.spin_rad_s, "--spin-rad-s");
    require_finite(c, c.partner_spin_rad_s, "--partner-spin-rad-s");
    if (c.partner_spin_rad_s != 0.0 && !pp)
        throw InputError(cli, "--partner-spin-rad-s", num(c.partner_spin_rad_s), "a wall does not spin");
    // Given, the partner's radius is the partner's; only its absence means "the particle's radius".
    if (c.text.count("--partner-radius-mm")) {
        if (!pp)
            throw InputError(cli, "--partner-radius-mm", shown(c, "--partner-radius-mm", c.partner_radius_mm),
                             "applies to a partner sphere only (give --partner)");
        check_radius_mm(c.partner_radius_mm, "--partner-radius-mm", shown(c, "--partner-radius-mm", c.partner_radius_mm));
    } else if (!(c.partner_radius_mm >= 0.0) || std::isinf(c.partner_radius_mm)) {
        throw InputError(cli, "--partner-radius-mm", num(c.partner_radius_mm), "must be positive and finite");
    }
    const Material mi = resolve_material(lib, c.particle, c.particle_option);
    if (std::isnan(mi.density_kg_m3) || mi.rigid())
        throw InputError(cli, c.particle_option, c.particle, "a particle needs a finite Y and a density rho");
    const Material mj = resolve_material(lib, pp ? c.partner : c.wall, pp ? "--partner" : "--wall");
    if (pp && (std::isnan(mj.density_kg_m3) || mj.rigid()))
        throw InputError(cli, "--partner", c.partner, "a partner sphere needs a finite Y and a density rho");

    double e = 0.0, mu = 0.0;
    const bool named = lib.has_material(mi.name) && lib.has_material(mj.name);
    if (c.restitution) {
        // The materials file's range (input/material_library.cpp): Eq. 7's damping ratio goes
        // through ln(e), and below 0.01 the contact is overdamped beyond any granular material.
        if (!(*c.restitution >= 0.01 && *c.restitution <= 1.0))
            throw InputError(cli, "--restitution", shown(c, "--restitution", *c.restitution),
                             "restitution must lie in [0.01, 1] (below 0.01 the contact is overdamped beyond any "
                             "granular material)");
        e = *c.restitution;
    }
    if (c.friction) {
        // The materials file's range: dry solids stay below about 2 (input/material_library.cpp).
        if (!(*c.friction >= 0.0 && *c.friction <= 10.0))
            throw InputError(cli, "--friction", shown(c, "--friction", *c.friction),
                             "friction coefficient must lie in [0, 10]");
        mu = *c.friction;
    }
    if (!c.restitution || !c.friction) {
        if (!named)
            throw InputError(cli, c.restitution ? "--friction" : "--restitution", "",
                             "required when a material is not in the materials file");
        const input::PairProperties props = lib.pair(mi.name, mj.name);
        if (!c.restitution) e = props.restitution;
        if (!c.friction) mu = props.friction;
    }

    verify::StepperCollisionInput in;
    const double ri = c.radius_mm * 1e-3;
    in.radius_i = ri;
    in.mass_i = contact::sphere_mass(ri, mi.density_kg_m3);
    if (pp) {
        const double rj = (c.partner_radius_mm > 0.0 ? c.partner_radius_mm : c.radius_mm) * 1e-3;
        in.wall = false;
        in.radius_j = rj;
        in.mass_j = contact::sphere_mass(rj, mj.density_kg_m3);
        in.pair = contact::particle_pair(mi, ri, mj, rj, mu, e);
        in.spin_j = c.partner_spin_rad_s;
        if (c.particle_velocity_m_s || c.partner_velocity_m_s)
            in.partner_velocity = c.partner_velocity_m_s.value_or(std::array<double, 2>{0.0, 0.0});
    } else {
        in.wall = true;
        in.pair = contact::particle_wall(mi, ri, mj, mu, e);
    }
    in.normal_speed = normal;
    in.tangential_speed = tangential;
    in.spin_i = c.spin_rad_s;
    in.options = contact_options(c);
    in.dashpot_velocity = dashpot_velocity(c.dashpot_velocity, "--dashpot");
    if (const auto p = verify::collision_problem(in)) {
        const auto [option, value] = culprit_option(c, p->culprit);
        throw InputError(cli, option, value, p->problem);
    }
    return in;
}

std::string describe(const CollisionChoice& c) {
    const std::string partner = c.partner.empty()
                                    ? "wall of " + c.wall
                                    : fmt::format("{} sphere r = {} mm", c.partner,
                                                  c.partner_radius_mm > 0 ? c.partner_radius_mm : c.radius_mm);
    std::string motion;
    if (c.particle_velocity_m_s || c.partner_velocity_m_s) {
        const auto vi = c.particle_velocity_m_s.value_or(std::array<double, 2>{0.0, 0.0});
        const auto vj = c.partner_velocity_m_s.value_or(std::array<double, 2>{0.0, 0.0});
        motion = fmt::format("velocities (x, z) ({}, {}) and ({}, {}) m/s", vi[0], vi[1], vj[0], vj[1]);
    } else if (c.normal_speed_m_s) {
        motion = fmt::format("normal speed {} m/s, tangential speed {} m/s", *c.normal_speed_m_s, c.tangential_speed_m_s);
    } else {
        motion = fmt::format("speed {} m/s at {} deg from the normal", c.speed_m_s, c.angle_deg);
    }
    if (c.spin_rad_s != 0.0 || c.partner_spin_rad_s != 0.0)
        motion += fmt::format(", spins {} and {} rad/s", c.spin_rad_s, c.partner_spin_rad_s);
    return fmt::format("{} sphere r = {} mm on {}, {}", c.particle, c.radius_mm, partner, motion);
}

}  // namespace tribo::study
