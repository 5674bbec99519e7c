#include "cases/dem_case.h"

#include "cases/input_error.h"
#include "cases/toml_access.h"

#include <filesystem>
#include <fmt/format.h>

#include <cmath>

namespace tribo::cases {

namespace fs = std::filesystem;

namespace {
std::string num(double v) { return fmt::format("{}", v); }

double optional_number(const TomlDocument& doc, const toml::value& t, const std::string& where, const std::string& key,
                       double fallback) {
    return has_key(t, key) ? require_number(doc, t, where, key) : fallback;
}
bool optional_bool(const TomlDocument& doc, const toml::value& t, const std::string& where, const std::string& key,
                   bool fallback) {
    if (!has_key(t, key)) return fallback;
    const toml::value& v = t.at(key);
    if (!v.is_boolean()) throw InputError(doc.path, join_key(where, key), toml_text(v), "is not true or false");
    return v.as_boolean();
}
int require_count(const TomlDocument& doc, const toml::value& t, const std::string& where, const std::string& key) {
    const double v = require_number(doc, t, where, key);
    if (v < 0 || v != std::floor(v) || v > 1e7)
        throw InputError(doc.path, join_key(where, key), num(v), "must be a whole number >= 0");
    return static_cast<int>(v);
}
}  // namespace

int DemCase::total_particles() const {
    int n = 0;
    for (const SpeciesSpec& s : species) n += s.count;
    return n;
}

void validate(const DemCase& c, const MaterialLibrary& lib) {
    const std::string& f = c.path;
    if (c.species.empty()) throw InputError(f, "species", "", "a case needs at least one [[species]]");
    const ChargerSpec& ch = c.charger;
    auto positive = [&](double v, const std::string& key, const std::string& unit) {
        if (!(v > 0.0) || !std::isfinite(v)) throw InputError(f, key, num(v), "must be positive and finite " + unit);
    };
    positive(ch.tube_inner_diameter_m * 1e3, "charger.tube_inner_diameter_mm", "[mm]");
    positive(ch.baffle_height_m * 1e3, "charger.baffle_height_mm", "[mm]");
    positive(ch.baffle_thickness_m * 1e3, "charger.baffle_thickness_mm", "[mm]");
    if (ch.baffle && (ch.pitch_angle_deg == 0.0 || !std::isfinite(ch.pitch_angle_deg)))
        throw InputError(f, "charger.pitch_angle_deg", num(ch.pitch_angle_deg), "must be a nonzero twist angle [deg]");
    if (ch.baffle_thickness_m >= ch.tube_inner_diameter_m / 2)
        throw InputError(f, "charger.baffle_thickness_mm", num(ch.baffle_thickness_m * 1e3), "must be below the tube radius");
    if (ch.tube_length_below_baffle_m < 0)
        throw InputError(f, "charger.tube_length_below_baffle_mm", num(ch.tube_length_below_baffle_m * 1e3), "must be >= 0");
    positive(ch.inlet_height_above_baffle_m * 1e3, "charger.inlet_height_above_baffle_mm", "[mm]");
    if (ch.collar_height_above_inlet_m < 0)
        throw InputError(f, "charger.collar_height_above_inlet_mm", num(ch.collar_height_above_inlet_m * 1e3), "must be >= 0");
    if (!lib.has_material(ch.wall_material))
        throw InputError(f, "charger.wall_material", ch.wall_material, "unknown material (not in " + lib.path() + ")");
    positive(c.feed.rate_per_s, "feed.rate_per_s", "[1/s]");
    if (!(c.feed.inlet_speed_m_s >= 0.0)) throw InputError(f, "feed.inlet_speed_m_s", num(c.feed.inlet_speed_m_s), "must be >= 0");
    if (c.run.dt_s < 0) throw InputError(f, "run.dt_s", num(c.run.dt_s), "must be > 0, or 0 for the default");
    positive(c.run.max_time_s, "run.max_time_s", "[s]");
    positive(c.run.holdup_interval_s, "run.holdup_interval_s", "[s]");
    positive(c.run.impact_speed_bound_m_s, "run.impact_speed_bound_m_s", "[m/s]");
    positive(c.run.stall_time_s, "run.stall_time_s", "[s]");
    if (c.run.vtk_every_steps < 0) throw InputError(f, "run.vtk_every_steps", num(c.run.vtk_every_steps), "must be >= 0");
    // The channel between the baffle's face and the tube is R - t/2 wide: a particle must fit.
    const double channel = ch.baffle ? ch.tube_inner_diameter_m / 2 - ch.baffle_thickness_m / 2 : ch.tube_inner_diameter_m;
    for (std::size_t k = 0; k < c.species.size(); ++k) {
        const SpeciesSpec& s = c.species[k];
        const std::string where = fmt::format("species[{}]", k);
        positive(s.radius_m * 1e3, where + ".radius_mm", "[mm]");
        if (2 * s.radius_m >= channel)
            throw InputError(f, where + ".radius_mm", num(s.radius_m * 1e3),
                             fmt::format("the particle does not fit the {} mm wide channel between baffle and tube",
                                         channel * 1e3));
        if (s.count < 0) throw InputError(f, where + ".count", num(s.count), "must be >= 0");
        if (!lib.has_material(s.material))
            throw InputError(f, where + ".material", s.material, "unknown material (not in " + lib.path() + ")");
        lib.pair(s.material, ch.wall_material);  // throws if the pair has no entry
        for (const SpeciesSpec& o : c.species) lib.pair(s.material, o.material);
    }
    if (c.total_particles() == 0) throw InputError(f, "species.count", "0", "the case has no particles");
}

DemCase load_dem_case(const std::string& path) {
    const TomlDocument doc = parse_toml_file(path);
    DemCase c;
    c.path = path;
    reject_unknown_keys(doc, doc.root, "", {"case", "species", "charger", "feed", "run", "charging"});
    const toml::value& k = require_table(doc, doc.root, "", "case");
    reject_unknown_keys(doc, k, "case", {"name", "seed", "materials", "description"});
    c.name = require_string(doc, k, "case", "name");
    const double seed = require_number(doc, k, "case", "seed");
    if (seed < 0 || seed != std::floor(seed)) throw InputError(path, "case.seed", num(seed), "must be a whole number >= 0");
    c.seed = static_cast<std::uint64_t>(seed);
    const std::string materials = has_key(k, "materials") ? require_string(doc, k, "case", "materials") : "../materials.toml";
    const fs::path mp = fs::path(materials).is_absolute() ? fs::path(materials) : fs::path(path).parent_path() / materials;
    c.materials_path = mp.lexically_normal().string();

    if (!has_key(doc.root, "species") || !doc.root.at("species").is_array())
        throw InputError(path, "species", "", "missing: give each species as a [[species]] table");
    const auto& arr = doc.root.at("species").as_array();
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string where = fmt::format("species[{}]", i);
        const toml::value& t = arr[i];
        reject_unknown_keys(doc, t, where, {"name", "material", "radius_mm", "count", "initial_charge_C"});
        SpeciesSpec s;
        s.material = require_string(doc, t, where, "material");
        s.radius_m = require_number(doc, t, where, "radius_mm") * 1e-3;
        s.count = require_count(doc, t, where, "count");
        s.name = has_key(t, "name") ? require_string(doc, t, where, "name") : fmt::format("{}-{}", s.material, s.radius_m * 1e3);
        if (has_key(t, "initial_charge_C")) {
            s.has_initial_charge = true;
            s.initial_charge_C = require_number(doc, t, where, "initial_charge_C");
        }
        c.species.push_back(s);
    }
    if (has_key(doc.root, "charger")) {
        const toml::value& t = require_table(doc, doc.root, "", "charger");
        reject_unknown_keys(doc, t, "charger",
                            {"baffle", "pitch_angle_deg", "baffle_height_mm", "baffle_thickness_mm", "tube_inner_diameter_mm",
                             "tube_length_below_baffle_mm", "inlet_height_above_baffle_mm", "collar_height_above_inlet_mm",
                             "wall_material"});
        ChargerSpec& ch = c.charger;
        ch.baffle = optional_bool(doc, t, "charger", "baffle", ch.baffle);
        ch.pitch_angle_deg = optional_number(doc, t, "charger", "pitch_angle_deg", ch.pitch_angle_deg);
        auto mm = [&](const std::string& key, double& target) {
            target = optional_number(doc, t, "charger", key, target * 1e3) * 1e-3;
        };
        mm("baffle_height_mm", ch.baffle_height_m);
        mm("baffle_thickness_mm", ch.baffle_thickness_m);
        mm("tube_inner_diameter_mm", ch.tube_inner_diameter_m);
        mm("tube_length_below_baffle_mm", ch.tube_length_below_baffle_m);
        mm("inlet_height_above_baffle_mm", ch.inlet_height_above_baffle_m);
        mm("collar_height_above_inlet_mm", ch.collar_height_above_inlet_m);
        if (has_key(t, "wall_material")) ch.wall_material = require_string(doc, t, "charger", "wall_material");
    }
    if (has_key(doc.root, "feed")) {
        const toml::value& t = require_table(doc, doc.root, "", "feed");
        reject_unknown_keys(doc, t, "feed", {"rate_per_s", "inlet_speed_m_s"});
        c.feed.rate_per_s = optional_number(doc, t, "feed", "rate_per_s", c.feed.rate_per_s);
        c.feed.inlet_speed_m_s = optional_number(doc, t, "feed", "inlet_speed_m_s", c.feed.inlet_speed_m_s);
    }
    if (has_key(doc.root, "run")) {
        const toml::value& t = require_table(doc, doc.root, "", "run");
        reject_unknown_keys(doc, t, "run", {"dt_s", "max_time_s", "holdup_interval_s", "vtk_every_steps", "impact_speed_bound_m_s",
                                            "stall_time_s"});
        c.run.dt_s = optional_number(doc, t, "run", "dt_s", c.run.dt_s);
        c.run.max_time_s = optional_number(doc, t, "run", "max_time_s", c.run.max_time_s);
        c.run.holdup_interval_s = optional_number(doc, t, "run", "holdup_interval_s", c.run.holdup_interval_s);
        c.run.vtk_every_steps = static_cast<long>(optional_number(doc, t, "run", "vtk_every_steps", 0));
        c.run.impact_speed_bound_m_s = optional_number(doc, t, "run", "impact_speed_bound_m_s", c.run.impact_speed_bound_m_s);
        c.run.stall_time_s = optional_number(doc, t, "run", "stall_time_s", c.run.stall_time_s);
    }
    if (has_key(doc.root, "charging")) {
        const toml::value& t = require_table(doc, doc.root, "", "charging");
        reject_unknown_keys(doc, t, "charging", {"species_parameters", "pair_parameters", "channels", "near_field",
                                                 "near_field_cutoff_mm", "baffle_images", "tube_images",
                                                 "electrostatic_forces", "force_update_steps"});
        c.charging.tube_images = optional_bool(doc, t, "charging", "tube_images", false);
        c.charging.electrostatic_forces = optional_bool(doc, t, "charging", "electrostatic_forces", false);
        const double fu = optional_number(doc, t, "charging", "force_update_steps", 50);
        if (!(fu >= 1) || fu != std::floor(fu))
            throw InputError(path, "charging.force_update_steps", fmt::format("{}", fu), "must be a whole number >= 1");
        c.charging.force_update_steps = static_cast<long>(fu);
        c.charging.near_field = optional_bool(doc, t, "charging", "near_field", true);
        c.charging.baffle_images = optional_bool(doc, t, "charging", "baffle_images", true);
        c.charging.near_field_cutoff_m =
            optional_number(doc, t, "charging", "near_field_cutoff_mm", c.charging.near_field_cutoff_m * 1e3) * 1e-3;
        if (!(c.charging.near_field_cutoff_m > 0.0))
            throw InputError(path, "charging.near_field_cutoff_mm", fmt::format("{}", c.charging.near_field_cutoff_m * 1e3),
                             "must be positive");
        auto resolve = [&](const std::string& key) {
            const std::string v = require_string(doc, t, "charging", key);
            const fs::path p = fs::path(v).is_absolute() ? fs::path(v) : fs::path(path).parent_path() / v;
            return p.lexically_normal().string();
        };
        c.charging.enabled = true;
        c.charging.species_parameters = resolve("species_parameters");
        c.charging.pair_parameters = has_key(t, "pair_parameters") ? resolve("pair_parameters") : "";
        if (has_key(t, "channels")) {
            const toml::value& ch = t.at("channels");
            if (!ch.is_array() || ch.as_array().empty())
                throw InputError(path, "charging.channels", toml_text(ch), "must list channels, e.g. [\"min\", \"avg\", \"max\"]");
            c.charging.channels.clear();
            for (const toml::value& v : ch.as_array()) {
                const std::string name = v.is_string() ? v.as_string().str : toml_text(v);
                if (name != "min" && name != "avg" && name != "max")
                    throw InputError(path, "charging.channels", name, "expected min, avg or max");
                c.charging.channels.push_back(name);
            }
        }
        if (c.charging.electrostatic_forces && c.charging.channels.size() != 1)
            throw InputError(path, "charging.channels", std::to_string(c.charging.channels.size()) + " channels",
                             "with electrostatic_forces = true the charges act on the motion: give exactly one channel");
    }
    const MaterialLibrary lib = MaterialLibrary::load(c.materials_path);
    validate(c, lib);
    return c;
}

std::string DemCase::resolved_toml() const {
    std::string s = "# resolved case: every value in force, defaults included (SI in names)\n";
    s += fmt::format("[case]\nname = \"{}\"\nseed = {}\nsource_file = \"{}\"\nmaterials = \"{}\"\n\n", name, seed, path,
                     materials_path);
    for (const SpeciesSpec& sp : species)
        s += fmt::format("[[species]]\nname = \"{}\"\nmaterial = \"{}\"\nradius_mm = {}\ncount = {}\n{}\n", sp.name,
                         sp.material, sp.radius_m * 1e3, sp.count,
                         sp.has_initial_charge ? fmt::format("initial_charge_C = {}\n", sp.initial_charge_C) : "");
    const ChargerSpec& c = charger;
    s += fmt::format("[charger]\nbaffle = {}\npitch_angle_deg = {}\nbaffle_height_mm = {}\nbaffle_thickness_mm = {}\n"
                     "tube_inner_diameter_mm = {}\ntube_length_below_baffle_mm = {}\ninlet_height_above_baffle_mm = {}\n"
                     "collar_height_above_inlet_mm = {}\nwall_material = \"{}\"\n\n",
                     c.baffle, c.pitch_angle_deg, c.baffle_height_m * 1e3, c.baffle_thickness_m * 1e3,
                     c.tube_inner_diameter_m * 1e3, c.tube_length_below_baffle_m * 1e3,
                     c.inlet_height_above_baffle_m * 1e3, c.collar_height_above_inlet_m * 1e3, c.wall_material);
    s += fmt::format("[feed]\nrate_per_s = {}\ninlet_speed_m_s = {}\n\n", feed.rate_per_s, feed.inlet_speed_m_s);
    if (charging.enabled) {
        s += fmt::format("[charging]\nspecies_parameters = \"{}\"\npair_parameters = \"{}\"\nchannels = [", charging.species_parameters,
                         charging.pair_parameters);
        for (std::size_t k = 0; k < charging.channels.size(); ++k) s += (k ? ", \"" : "\"") + charging.channels[k] + "\"";
        s += fmt::format("]\nnear_field = {}\nnear_field_cutoff_mm = {}\nbaffle_images = {}\ntube_images = {}\n"
                         "electrostatic_forces = {}\nforce_update_steps = {}\n\n",
                         charging.near_field, charging.near_field_cutoff_m * 1e3, charging.baffle_images,
                         charging.tube_images, charging.electrostatic_forces, charging.force_update_steps);
    }
    s += fmt::format("[run]\ndt_s = {}\nmax_time_s = {}\nholdup_interval_s = {}\nvtk_every_steps = {}\n"
                     "impact_speed_bound_m_s = {}\nstall_time_s = {}\n",
                     run.dt_s, run.max_time_s, run.holdup_interval_s, run.vtk_every_steps, run.impact_speed_bound_m_s,
                     run.stall_time_s);
    return s;
}

}  // namespace tribo::cases
