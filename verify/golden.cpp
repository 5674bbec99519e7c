#include "verify/golden.h"

#include "verify/convergence.h"
#include "verify/normal_impact.h"
#include "verify/oblique_impact.h"

#include <fmt/format.h>

#include <sstream>
#include <stdexcept>

namespace tribo::verify {

using namespace tribo::contact;

namespace {

struct Spec {
    const char* name;
    model::Material particle;
    double radius_mm;
    bool wall;
    model::Material partner;  // the wall's material for a wall
    double partner_radius_mm;
    double restitution, friction;
    double normal_speed, tangential_speed, spin_i, spin_j;
    bool no_tension = false;
};

// Materials inline (SI), so that the cases do not depend on the materials file.
const model::Material ptfe{"PTFE", 0.5e9, 0.46, 2200.0};
const model::Material pa66{"PA66", 2.8e9, 0.40, 1140.0};
const model::Material aluminium{"Al", 7e10, 0.3, 2699.0};

std::string material_text(const model::Material& m, bool density) {
    if (m.rigid()) return "rigid";
    return density ? fmt::format("Y={},nu={},rho={}", m.youngs_modulus_Pa, m.poisson_ratio, m.density_kg_m3)
                   : fmt::format("Y={},nu={}", m.youngs_modulus_Pa, m.poisson_ratio);
}

GoldenCase make_case(const Spec& s, bool oblique) {
    GoldenCase g;
    g.name = s.name;
    g.oblique = oblique;
    StepperCollisionInput& c = g.collision;
    const double ri = s.radius_mm * 1e-3, rj = s.partner_radius_mm * 1e-3;
    c.radius_i = ri, c.mass_i = sphere_mass(ri, s.particle.density_kg_m3);
    c.wall = s.wall;
    if (s.wall) {
        c.pair = particle_wall(s.particle, ri, s.partner, s.friction, s.restitution);
    } else {
        c.radius_j = rj, c.mass_j = sphere_mass(rj, s.partner.density_kg_m3);
        c.pair = particle_pair(s.particle, ri, s.partner, rj, s.friction, s.restitution);
    }
    c.normal_speed = s.normal_speed, c.tangential_speed = s.tangential_speed;
    c.spin_i = s.spin_i, c.spin_j = s.spin_j;
    c.options.contact_end = s.no_tension ? ContactEnd::no_tension : ContactEnd::zero_overlap;
    g.command = fmt::format("tribo verify {} --particle {} --radius-mm {} {} {}", oblique ? "oblique" : "normal",
                            material_text(s.particle, true), s.radius_mm,
                            s.wall ? "--wall" : "--partner", material_text(s.partner, !s.wall));
    if (!s.wall) g.command += fmt::format(" --partner-radius-mm {}", s.partner_radius_mm);
    g.command += fmt::format(" --restitution {} --friction {}", s.restitution, s.friction);
    if (oblique) {
        g.command += fmt::format(" --normal-speed-m-s {} --tangential-speed-m-s {}", s.normal_speed, s.tangential_speed);
        if (s.spin_i != 0.0) g.command += fmt::format(" --spin-rad-s {}", s.spin_i);
        if (s.spin_j != 0.0) g.command += fmt::format(" --partner-spin-rad-s {}", s.spin_j);
    } else {
        g.command += fmt::format(" --speed-m-s {}", s.normal_speed);
    }
    if (s.no_tension) g.command += " --no-tension";
    return g;
}

std::string format_value(double v) { return fmt::format("{:.15e}", v); }

}  // namespace

std::vector<GoldenCase> golden_cases(bool oblique) {
    // sin 45 and cos 45 of 0.4 m/s as the command line computes them would differ in the last
    // bit; the oblique cases give the normal and tangential speeds directly.
    const double v45 = 0.28284271247461906;  // 0.4 / sqrt(2)
    const std::vector<Spec> normal{
        {"ptfe_on_aluminium_wall", ptfe, 1.59, true, aluminium, 0.0, 0.5, 0.1, 1.0, 0.0, 0.0, 0.0},
        {"pa66_pair", pa66, 1.59, false, pa66, 1.59, 0.9, 0.35, 2.0, 0.0, 0.0, 0.0},
        {"pa66_on_rigid_wall_elastic", pa66, 4.76, true, model::rigid_material(), 0.0, 1.0, 0.35, 0.3, 0.0, 0.0, 0.0},
        {"aluminium_pair_no_tension", aluminium, 100.0, false, aluminium, 100.0, 0.5, 0.4, 0.4, 0.0, 0.0, 0.0, true},
        {"ptfe_on_pa66_unequal", ptfe, 0.794, false, pa66, 3.18, 0.3, 0.2, 0.5, 0.0, 0.0, 0.0},
    };
    const std::vector<Spec> oblique_specs{
        // The 45 degree case (gross sliding was returned) and its wall counterpart.
        {"aluminium_pair_45deg", aluminium, 100.0, false, aluminium, 100.0, 0.5, 0.4, v45, v45, 0.0, 0.0},
        {"aluminium_wall_45deg", aluminium, 100.0, true, aluminium, 0.0, 0.5, 0.4, v45, v45, 0.0, 0.0},
        // Gross sliding throughout (closed forms hold), and sticking with transitions.
        {"pa66_wall_gross_sliding", pa66, 1.59, true, aluminium, 0.0, 0.7, 0.1, 0.5, 2.0, 0.0, 0.0},
        {"pa66_wall_sticking", pa66, 1.59, true, aluminium, 0.0, 0.7, 0.5, 1.0, 0.2, 0.0, 0.0},
        // Spin: a normal impact of a spinning sphere (as Chung & Ooi 2011, test 6), and a pair of
        // unequal spheres with both spinning.
        {"aluminium_wall_spinning", aluminium, 100.0, true, aluminium, 0.0, 0.5, 0.4, 0.2, 0.0, 5.0, 0.0},
        {"ptfe_pa66_pair_spinning", ptfe, 1.59, false, pa66, 3.18, 0.5, 0.3, 0.8, 0.3, 100.0, -50.0},
        // No friction.
        {"ptfe_wall_frictionless", ptfe, 1.59, true, aluminium, 0.0, 0.5, 0.0, 0.5, 0.5, 0.0, 0.0},
    };
    std::vector<GoldenCase> cases;
    for (const Spec& s : oblique ? oblique_specs : normal) cases.push_back(make_case(s, oblique));
    return cases;
}

std::vector<std::pair<std::string, double>> golden_values(const GoldenCase& g) {
    if (!g.oblique) {
        NormalImpactInput in;
        in.pair = g.collision.pair;
        in.speed = g.collision.normal_speed;
        in.contact_end = g.collision.options.contact_end;
        const NormalImpactResult r = cvode_normal_impact(in);
        return {{"delta_max_m", r.max_overlap_m},   {"F_max_N", r.max_force_N},
                {"t_contact_s", r.contact_time_s},  {"e_n", r.restitution},
                {"dA_m2", r.delta_area_m2},          {"sum_dA_per_step_m2", r.area_increment_sum_m2}};
    }
    const ObliqueImpactResult r = cvode_oblique_impact(oblique_input(g.collision));
    return {{"delta_max_m", r.max_overlap_m},
            {"t_contact_s", r.contact_time_s},
            {"e_n", r.normal_restitution},
            {"e_t_centre", r.tangential_restitution},
            {"rebound_spin_rad_s", r.rebound_spin_i},
            {"rebound_spin_partner_rad_s", r.rebound_spin_j},
            {"rebound_angle_contact_deg", r.rebound_angle_contact_deg},
            {"dA_m2", r.delta_area_m2},
            {"stick_slip_transitions", static_cast<double>(r.stick_slip_transitions)}};
}

std::string golden_file_text(bool oblique) {
    const char* which = oblique ? "oblique" : "normal";
    std::string out = fmt::format(
        "# Golden answers of `tribo verify {0}`: CVODE's key outputs (rtol 1e-12) for representative\n"
        "# collisions, SI units (radii on the command lines in mm). Generated by\n"
        "#     ./build/app/tribo verify golden --write verify/golden\n"
        "# and checked by tests/regression/test_verify_golden.cpp, which recomputes every value through the library.\n"
        "# Each [case] gives the same collision as a command line; do not edit the values by hand.\n",
        which);
    for (const GoldenCase& g : golden_cases(oblique)) {
        out += fmt::format("\n[{}]\ncommand = {}\n", g.name, g.command);
        for (const auto& [key, value] : golden_values(g)) out += fmt::format("{} = {}\n", key, format_value(value));
    }
    return out;
}

std::vector<GoldenEntry> parse_golden_file(const std::string& text) {
    std::vector<GoldenEntry> entries;
    std::istringstream in(text);
    std::string line, current;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (line.front() == '[' && line.back() == ']') {
            current = line.substr(1, line.size() - 2);
            continue;
        }
        const auto eq = line.find(" = ");
        if (eq == std::string::npos || current.empty()) throw std::runtime_error("golden file: bad line '" + line + "'");
        const std::string key = line.substr(0, eq);
        if (key == "command") continue;
        entries.push_back({current, key, std::stod(line.substr(eq + 3))});
    }
    return entries;
}

}  // namespace tribo::verify
