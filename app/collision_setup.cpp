#include "app/collision_setup.h"

#include "cases/input_error.h"
#include "dem/contact/contact_law.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <sstream>

namespace tribo::app {

using contact::Material;

namespace {
const std::string cli = "command line";
std::string num(double v) { return fmt::format("{}", v); }

double parse_number(const std::string& text, const std::string& option) {
    std::size_t used = 0;
    double v = 0.0;
    try {
        v = std::stod(text, &used);
    } catch (...) {
        throw InputError(cli, option, text, "is not a number");
    }
    if (used != text.size()) throw InputError(cli, option, text, "is not a number");
    return v;
}
}  // namespace

void require_positive(double value, const std::string& option) {
    if (!(value > 0.0) || std::isinf(value)) throw InputError(cli, option, num(value), "must be positive and finite");
}

Material resolve_material(const cases::MaterialLibrary& lib, const std::string& spec, const std::string& option) {
    if (spec == "rigid") return contact::rigid_material();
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
        if (key == "Y") m.youngs_modulus_Pa = v, has_y = true, cases::check_youngs_modulus(v, cli, where);
        else if (key == "nu") m.poisson_ratio = v, has_nu = true, cases::check_poisson_ratio(v, cli, where);
        else if (key == "rho") m.density_kg_m3 = v, has_rho = true, cases::check_density(v, cli, where);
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

verify::StepperCollisionInput make_collision(const cases::MaterialLibrary& lib, const CollisionChoice& c) {
    require_positive(c.radius_mm, "--radius-mm");
    require_positive(c.speed_m_s, "--speed-m-s");
    if (!(c.angle_deg >= 0.0 && c.angle_deg < 90.0))
        throw InputError(cli, "--angle-deg", num(c.angle_deg), "must lie in [0, 90) degrees from the normal");
    if (c.partner_radius_mm < 0.0) throw InputError(cli, "--partner-radius-mm", num(c.partner_radius_mm), "must be positive");
    const Material mi = resolve_material(lib, c.particle, "--particle");
    if (std::isnan(mi.density_kg_m3) || mi.rigid())
        throw InputError(cli, "--particle", c.particle, "a particle needs a finite Y and a density rho");
    const bool pp = !c.partner.empty();
    const Material mj = resolve_material(lib, pp ? c.partner : c.wall, pp ? "--partner" : "--wall");
    if (pp && (std::isnan(mj.density_kg_m3) || mj.rigid()))
        throw InputError(cli, "--partner", c.partner, "a partner sphere needs a finite Y and a density rho");

    double e = 0.0, mu = 0.0;
    const bool named = lib.has_material(mi.name) && lib.has_material(mj.name);
    if (c.restitution) {
        cases::check_restitution(*c.restitution, cli, "--restitution");
        e = *c.restitution;
    }
    if (c.friction) {
        cases::check_friction(*c.friction, cli, "--friction");
        mu = *c.friction;
    }
    if (!c.restitution || !c.friction) {
        if (!named)
            throw InputError(cli, c.restitution ? "--friction" : "--restitution", "",
                             "required when a material is not in the materials file");
        const cases::PairProperties props = lib.pair(mi.name, mj.name);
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
    } else {
        in.wall = true;
        in.pair = contact::particle_wall(mi, ri, mj, mu, e);
    }
    const double th = c.angle_deg * std::numbers::pi / 180.0;
    in.normal_speed = c.speed_m_s * std::cos(th);
    in.tangential_speed = c.speed_m_s * std::sin(th);
    in.options = contact_options(c);
    in.dashpot_velocity = dashpot_velocity(c.dashpot_velocity, "--dashpot");
    return in;
}

std::string describe(const CollisionChoice& c) {
    const std::string partner = c.partner.empty()
                                    ? "wall of " + c.wall
                                    : fmt::format("{} sphere r = {} mm", c.partner,
                                                  c.partner_radius_mm > 0 ? c.partner_radius_mm : c.radius_mm);
    return fmt::format("{} sphere r = {} mm on {}, speed {} m/s at {} deg from the normal", c.particle, c.radius_mm,
                       partner, c.speed_m_s, c.angle_deg);
}

}  // namespace tribo::app
