#include "dem/liggghts/deck.h"

#include "model/input_error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tribo::liggghts {

void check_liggghts_case(const model::DemCase& c, const input::MaterialLibrary& lib) {
    const auto refuse = [&](const std::string& key, const std::string& value, const std::string& why) {
        throw InputError(c.path, key, value, "the LIGGGHTS engine cannot run this: " + why);
    };
    if (c.charging.enabled && c.charging.electrostatic_forces)
        refuse("charging.electrostatic_forces", "true", "the electrostatic forces are not carried across ranks; run it on "
                                                         "our engine (--engine tribo)");
    if (c.charging.enabled && c.charging.near_field)
        refuse("charging.near_field", "true", "the near field (Eq. 22) is not carried across ranks; give --no-near-field "
                                              "(the report measures what it changes on our engine)");
    if (c.contact.shear_dashpot != "while_sticking")
        refuse("contact.shear_dashpot", c.contact.shear_dashpot, "LIGGGHTS' tangential history cuts the shear dashpot "
                                                                 "during slip, the while_sticking reading only");
    if (c.contact.wall_curvature != "flat")
        refuse("contact.wall_curvature", c.contact.wall_curvature, "LIGGGHTS' walls take r* = r (the flat reading)");
    const auto finite = [&](const std::string& name, const std::string& key) {
        if (lib.material(name).rigid()) refuse(key, name, "LIGGGHTS needs a finite Young's modulus for every material");
    };
    finite(c.charger.wall_material, "charger.wall_material");
    for (const model::SpeciesSpec& s : c.species) finite(s.material, "species." + s.name + ".material");
}

namespace {
std::string numbers(const std::vector<double>& v) {
    std::string s;
    for (double x : v) s += fmt::format(" {}", x);  // shortest form that reads back exactly
    return s;
}
}  // namespace

Deck build_deck(const model::DemCase& c, const run::ChargerModel& m, const input::MaterialLibrary& lib,
                const DeckInput& in) {
    Deck d;
    const int n = static_cast<int>(m.species.size());
    const int types = n + 1;
    d.wall_type = n + 1;
    double r_max = 0.0;
    for (const model::Species& s : m.species) r_max = std::max(r_max, s.radius_m);
    const double R = m.tube_radius, half = R + 2.0 * r_max;
    // Below the open bottom by four radii: a particle there left (our engine removes it at
    // z + r < z_exit, the run deletes it then) and nothing can bring it back.
    d.z_low = m.z_exit - 4.0 * r_max;
    // Above the collar by the escape margin (contact_fix.cpp) and a radius: a box no taller than
    // the charger, so that LIGGGHTS' split of it along the axis shares the particles out.
    const double z_high = m.z_top + escape_margin_m + 2.0 * r_max;
    auto& k = d.commands;
    k.push_back("atom_style granular");
    k.push_back("atom_modify map array sort 0 0.0");  // atom->map(tag) (the run inserts with its own tags); no sorting
    k.push_back("boundary f f f");
    k.push_back("processors 1 1 *");       // ranks split the charger along its axis
    k.push_back("newton off");             // LIGGGHTS: granular contact history requires it
    k.push_back("communicate single vel yes");
    k.push_back("units si");
    k.push_back("hard_particles yes");     // allows Young's moduli above 1 GPa in SI units (aluminium)
    k.push_back(fmt::format("region tribo_box block {} {} {} {} {} {} units box", -half, half, -half, half, d.z_low, z_high));
    k.push_back(fmt::format("create_box {} tribo_box", types));
    k.push_back(fmt::format("neighbor {} bin", in.skin_m));
    k.push_back("neigh_modify delay 0");
    // Per type: the species' materials, then the wall's (Eqs. 4 and 10 combine them per pair).
    std::vector<const model::Material*> mat;
    std::vector<std::string> mat_name;
    for (const model::SpeciesSpec& s : c.species) mat.push_back(&lib.material(s.material)), mat_name.push_back(s.material);
    mat.push_back(&lib.material(c.charger.wall_material));
    mat_name.push_back(c.charger.wall_material);
    std::vector<double> E, nu, e, mu;
    for (int a = 0; a < types; ++a) E.push_back(mat[a]->youngs_modulus_Pa), nu.push_back(mat[a]->poisson_ratio);
    for (int a = 0; a < types; ++a)
        for (int b = 0; b < types; ++b) {
            if (a == n && b == n) {  // wall on wall never meets; LIGGGHTS wants a valid entry
                e.push_back(0.5), mu.push_back(0.5);
                continue;
            }
            const input::PairProperties p = lib.pair(mat_name[a], mat_name[b]);
            e.push_back(p.restitution), mu.push_back(p.friction);
        }
    k.push_back("fix tribo_m1 all property/global youngsModulus peratomtype" + numbers(E));
    k.push_back("fix tribo_m2 all property/global poissonsRatio peratomtype" + numbers(nu));
    k.push_back(fmt::format("fix tribo_m3 all property/global coefficientRestitution peratomtypepair {}", types) + numbers(e));
    k.push_back(fmt::format("fix tribo_m4 all property/global coefficientFriction peratomtypepair {}", types) + numbers(mu));
    k.push_back("pair_style gran model hertz tangential history");
    k.push_back("pair_coeff * *");
    k.push_back(fmt::format("timestep {}", in.dt_s));
    const double g = -engine::EngineSettings{}.gravity.z();  // our engine's gravity, pointing down the axis
    k.push_back(fmt::format("fix tribo_gravity all gravity {} vector 0.0 0.0 -1.0", g));
    k.push_back(fmt::format("fix tribo_tube all wall/gran model hertz tangential history primitive type {} zcylinder {} 0.0 0.0",
                            d.wall_type, R));
    if (m.walls.baffle) {
        k.push_back(fmt::format("fix tribo_baffle_mesh all mesh/surface file {} type {}", in.baffle_stl, d.wall_type));
        k.push_back("fix tribo_baffle all wall/gran model hertz tangential history mesh n_meshes 1 meshes tribo_baffle_mesh");
    }
    // Per-atom values that migrate with the atoms: the charges of each channel, our particle id
    // and the exit flag (sent to ghosts: a contact needs its partner's charge), and the wall
    // bookkeeping and particle tallies (owner only). Defined before any atom exists.
    const auto zeros = [](int count) {
        std::string s;
        for (int i = 0; i < count; ++i) s += " 0.0";
        return s;
    };
    k.push_back(fmt::format("fix {0} all property/atom {0} vector yes yes no", charge_property) + zeros(in.channels + 2));
    k.push_back(fmt::format("fix {0} all property/atom {0} vector yes no no", wall_property) + zeros(in.wall_properties));
    k.push_back("fix tribo_integrate all nve/sphere");
    k.push_back("thermo_modify lost ignore norm no");
    return d;
}

}  // namespace tribo::liggghts
