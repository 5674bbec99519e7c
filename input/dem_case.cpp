#include "input/dem_case.h"

#include "input/toml_access.h"
#include "input/unpublished.h"
#include "model/input_error.h"

#include <filesystem>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

namespace tribo::input {

namespace fs = std::filesystem;

namespace {
std::string num(double v) { return fmt::format("{}", v); }
// A value converted back to the unit of the file (m to mm): 15 digits drop the conversion's
// last-bit noise (1e-9 mm, not 1.0000000000000003e-09).
std::string converted(double v) { return fmt::format("{:.15g}", v); }

// Validity limits: what the model can mean at all (not the plausible ranges of unpublished
// inputs). Lengths in metres, times in seconds.
constexpr double max_length_m = 10.0;           // a laboratory or industrial charger, not a kilometre of tube
constexpr double max_time_s = 1e6;              // about 12 days of simulated time
constexpr double max_speed_m_s = 100.0;         // far above any feed or impact speed of a charger
constexpr long long max_total_particles = 10'000'000;  // the cluster-scale bound (LIGGGHTS issue); int-safe
// The smallest particle the model describes: below about 10 um van der Waals adhesion outweighs
// gravity (granular Bond number above 1; Castellanos 2005, Adv. Phys. 54, 263) and air drag sets
// the motion, neither of which the model has; the default time step (a Rayleigh time, linear in
// the radius) also falls towards nanoseconds. A radius below it is most often a unit slip (um for mm).
constexpr double min_radius_m = 10e-6;
// A baffle thinner than this is not a part that can be made (sheet metal starts at about 0.1 mm)
// and its walls' contact normals flip within one overlap.
constexpr double min_baffle_thickness_m = 10e-6;
constexpr int max_baffle_segments = 10;  // the multi-segment chargers of Trigwell et al. and Quinn et al. have a few
// Air breaks down at about 3 MV/m (Paschen, near atmospheric pressure): a sphere cannot hold more
// than q = 4 pi eps0 r^2 E_b (Gauss's law at its surface); a larger initial charge means nothing.
constexpr double air_breakdown_V_m = 3e6;
constexpr double eps0_F_m = 8.8541878128e-12;   // CODATA 2018

// A value in [lo, hi] and finite; `unit` names the unit the user wrote it in, `scale` converts.
void require_range(const std::string& f, const std::string& key, double v_si, double lo, double hi, double scale,
                   const std::string& unit, bool lo_open = false) {
    const double v = v_si * scale;
    const bool ok = std::isfinite(v_si) && (lo_open ? v_si > lo : v_si >= lo) && v_si <= hi;
    if (!ok)
        throw InputError(f, key, scale == 1.0 ? num(v) : converted(v),
                         fmt::format("must be finite and in {}{}, {}] {}", lo_open ? "(" : "[", num(lo * scale),
                                     num(hi * scale), unit));
}

// A whole number read as a TOML integer (never through a double, which rounds above 2^53).
long long require_integer(const TomlDocument& doc, const toml::value& t, const std::string& where, const std::string& key,
                          long long lo, long long hi) {
    if (!has_key(t, key)) throw InputError(doc.path, join_key(where, key), "", "missing (a whole number is required)");
    const toml::value& v = t.at(key);
    if (!v.is_integer())
        throw InputError(doc.path, join_key(where, key), toml_text(v),
                         fmt::format("must be a whole number written as an integer, in [{}, {}]", lo, hi));
    if (!integer_literal_fits(v))
        throw InputError(doc.path, join_key(where, key), toml_text(v), "is outside TOML's integer range [-2^63, 2^63 - 1]");
    const long long n = v.as_integer();
    if (n < lo || n > hi)
        throw InputError(doc.path, join_key(where, key), toml_text(v), fmt::format("must lie in [{}, {}]", lo, hi));
    return n;
}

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

// A case name becomes part of folder and file names (always with a prefix or suffix): no folder
// separators, no control characters.
void check_case_name(const std::string& f, const std::string& name) {
    const bool ok = !name.empty() && name.size() <= 200 && std::none_of(name.begin(), name.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == '/' || c == '\\';
    });
    if (!ok)
        throw InputError(f, "case.name", name,
                         "must be 1-200 characters without '/', '\\' or control characters (it names result files)");
}
// A species name becomes a CSV column name and a cell: no separators, quotes or control characters.
void check_species_name(const std::string& f, const std::string& key, const std::string& name) {
    const bool ok = !name.empty() && name.size() <= 100 && std::none_of(name.begin(), name.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || c == ',' || c == '"' || c == 0x7f;
    });
    if (!ok) throw InputError(f, key, name, "must be 1-100 characters without commas, quotes or control characters");
}
}  // namespace

void validate(const model::DemCase& c, const MaterialLibrary& lib) {
    const std::string& f = c.path;
    if (c.species.empty()) throw InputError(f, "species", "", "a case needs at least one [[species]]");
    check_case_name(f, c.name);
    if (c.seed > model::max_seed) throw InputError(f, "case.seed", fmt::format("{}", c.seed), fmt::format("must lie in [0, {}]", model::max_seed));
    const model::ChargerSpec& ch = c.charger;
    auto length = [&](double v, const std::string& key, bool zero_allowed) {
        require_range(f, key, v, 0.0, max_length_m, 1e3, "[mm]", !zero_allowed);
    };
    length(ch.tube_inner_diameter_m, "charger.tube_inner_diameter_mm", false);
    length(ch.baffle_height_m, "charger.baffle_height_mm", false);
    length(ch.baffle_thickness_m, "charger.baffle_thickness_mm", false);
    length(ch.tube_length_below_baffle_m, "charger.tube_length_below_baffle_mm", true);
    length(ch.inlet_height_above_baffle_m, "charger.inlet_height_above_baffle_mm", false);
    length(ch.collar_height_above_inlet_m, "charger.collar_height_above_inlet_mm", true);
    length(ch.segment_gap_m, "charger.segment_gap_mm", true);
    if (ch.baffle_segments < 1 || ch.baffle_segments > max_baffle_segments)
        throw InputError(f, "charger.baffle_segments", fmt::format("{}", ch.baffle_segments),
                         fmt::format("must be a whole number from 1 to {}", max_baffle_segments));
    require_range(f, "charger.segment_angle_deg", ch.segment_angle_deg, 0.0, 360.0, 1.0, "[deg]");
    if (ch.baffle) {
        // Ten full turns over the baffle's height is far beyond any charger (the paper: 180-540 deg).
        if (ch.pitch_angle_deg == 0.0 || !std::isfinite(ch.pitch_angle_deg) || std::abs(ch.pitch_angle_deg) > 3600.0)
            throw InputError(f, "charger.pitch_angle_deg", num(ch.pitch_angle_deg),
                             "must be a nonzero twist angle of at most 3600 in magnitude [deg]");
    }
    // The mesh's triangles grow as the step^-2 (dem/geometry/baffle_mesh.h): 13.8 thousand at 3 deg,
    // about half a million at 0.5 deg, the finest allowed.
    require_range(f, "charger.baffle_mesh_step_deg", ch.baffle_mesh_step_deg, 0.5, 90.0, 1.0, "[deg]");
    require_range(f, "charger.baffle_thickness_mm", ch.baffle_thickness_m, min_baffle_thickness_m, max_length_m, 1e3,
                  "[mm] (a thinner baffle is not a part that can be made)");
    if (ch.baffle_thickness_m >= ch.tube_inner_diameter_m / 2)
        throw InputError(f, "charger.baffle_thickness_mm", num(ch.baffle_thickness_m * 1e3), "must be below the tube radius");
    if (!lib.has_material(ch.wall_material))
        throw InputError(f, "charger.wall_material", ch.wall_material, "unknown material (not in " + lib.path() + ")");
    require_range(f, "feed.inlet_speed_m_s", c.feed.inlet_speed_m_s, 0.0, max_speed_m_s, 1.0, "[m/s]");
    require_range(f, "feed.inlet_lateral_speed_m_s", c.feed.inlet_lateral_speed_m_s, 0.0, max_speed_m_s, 1.0, "[m/s]");
    // The slab a due particle falls back to when the plane is full lies inside the collar.
    require_range(f, "feed.stream_height_mm", c.feed.stream_height_m, 0.0, ch.collar_height_above_inlet_m, 1e3,
                  "[mm] (at most charger.collar_height_above_inlet_mm)");
    // Random sequential addition of equal spheres jams at a solid fraction of 0.384 (Zhang and
    // Torquato 2013, Phys. Rev. E 88, 053312); 0.35 at most (measured against the cylinder the
    // centres reach, insertion.h) filled every sample tried, up to 4 mm spheres in the 19 mm tube.
    require_range(f, "feed.region_solid_fraction", c.feed.region_solid_fraction, 0.0, 0.35, 1.0, "", true);
    if (!(c.run.dt_s == 0.0))
        require_range(f, "run.dt_s", c.run.dt_s, 0.0, 1.0, 1.0, "[s] (or 0 for the default rule)", true);
    require_range(f, "run.max_time_s", c.run.max_time_s, 0.0, max_time_s, 1.0, "[s]", true);
    require_range(f, "run.holdup_interval_s", c.run.holdup_interval_s, 0.0, c.run.max_time_s, 1.0,
                  "[s] (at most run.max_time_s)", true);
    require_range(f, "run.impact_speed_bound_m_s", c.run.impact_speed_bound_m_s, 0.0, max_speed_m_s, 1.0, "[m/s]", true);
    require_range(f, "run.stall_time_s", c.run.stall_time_s, 0.0, max_time_s, 1.0, "[s]", true);
    if (c.run.vtk_every_steps < 0)
        throw InputError(f, "run.vtk_every_steps", fmt::format("{}", c.run.vtk_every_steps), "must be >= 0");
    if (c.charging.enabled) {
        require_range(f, "charging.near_field_cutoff_mm", c.charging.near_field_cutoff_m, 0.0, max_length_m, 1e3, "[mm]", true);
        for (std::size_t a = 0; a < c.charging.channels.size(); ++a)
            for (std::size_t b = 0; b < a; ++b)
                if (c.charging.channels[a] == c.charging.channels[b])
                    throw InputError(f, "charging.channels", c.charging.channels[a], "names a channel twice");
    }
    // The channel between the baffle's face and the tube is R - t/2 wide: a particle must fit.
    const double channel = ch.baffle ? ch.tube_inner_diameter_m / 2 - ch.baffle_thickness_m / 2 : ch.tube_inner_diameter_m;
    for (std::size_t k = 0; k < c.species.size(); ++k) {
        const model::SpeciesSpec& s = c.species[k];
        const std::string where = fmt::format("species[{}]", k);
        check_species_name(f, where + ".name", s.name);
        for (std::size_t j = 0; j < k; ++j)
            if (c.species[j].name == s.name) throw InputError(f, where + ".name", s.name, "names a species twice");
        require_range(f, where + ".radius_mm", s.radius_m, min_radius_m, max_length_m, 1e3,
                      "[mm] (below 0.01 mm adhesion and air drag, which the model leaves out, outweigh gravity: "
                      "a radius in the wrong unit?)");
        if (2 * s.radius_m >= channel)
            throw InputError(f, where + ".radius_mm", num(s.radius_m * 1e3),
                             fmt::format("the particle does not fit the {} mm wide channel between baffle and tube",
                                         channel * 1e3));
        if (s.count < 0 || s.count > max_total_particles)
            throw InputError(f, where + ".count", fmt::format("{}", s.count), fmt::format("must lie in [0, {}]", max_total_particles));
        if (s.has_initial_charge) {
            const double q_max = 4.0 * std::numbers::pi * eps0_F_m * s.radius_m * s.radius_m * air_breakdown_V_m;
            if (!std::isfinite(s.initial_charge_C) || std::abs(s.initial_charge_C) > q_max)
                throw InputError(f, where + ".initial_charge_C", num(s.initial_charge_C),
                                 fmt::format("must be finite and at most {:.3e} C in magnitude (air breaks down at 3 MV/m "
                                             "at the surface of this sphere)",
                                             q_max));
        }
    }
    // The baffle's section of the tube holds particles: at least one diameter of the largest.
    double largest_radius = 0.0;
    for (const model::SpeciesSpec& s : c.species) largest_radius = std::max(largest_radius, s.radius_m);
    if (!(ch.baffle_height_m >= 2.0 * largest_radius))
        throw InputError(f, "charger.baffle_height_mm", converted(ch.baffle_height_m * 1e3),
                         fmt::format("must be at least one particle diameter, {} mm (the largest species): a shorter "
                                     "baffle section is not a charger",
                                     converted(2.0 * largest_radius * 1e3)));
    // Particles enter centred on the inlet plane (dem/run/insertion.h): one radius above the
    // baffle's top edge at least, or they are inserted overlapping it.
    if (!(ch.inlet_height_above_baffle_m >= largest_radius))
        throw InputError(f, "charger.inlet_height_above_baffle_mm", converted(ch.inlet_height_above_baffle_m * 1e3),
                         fmt::format("must be at least the largest particle radius, {} mm: particles enter centred on "
                                     "the inlet plane and would overlap the baffle's top edge",
                                     converted(largest_radius * 1e3)));
    // Every material known before any pair is looked up, so that an unknown one is named in the case.
    for (std::size_t k = 0; k < c.species.size(); ++k) {
        if (!lib.has_material(c.species[k].material))
            throw InputError(f, fmt::format("species[{}].material", k), c.species[k].material,
                             "unknown material (not in " + lib.path() + ")");
        // A rigid particle has no Hertz contact (Eq. 2 needs a finite Y*): only a wall may be rigid.
        const model::Material& m = lib.material(c.species[k].material);
        if (!std::isfinite(m.youngs_modulus_Pa) || !(m.youngs_modulus_Pa > 0.0))
            throw InputError(lib.path(), "material." + m.name + ".youngs_modulus_Pa", num(m.youngs_modulus_Pa),
                             fmt::format("species[{}] of {} is made of it: a particle needs a finite, positive Young's "
                                         "modulus (Hertz contact, Eq. 2); only a wall may be rigid",
                                         k, f));
    }
    for (const model::SpeciesSpec& s : c.species) {
        lib.pair(s.material, ch.wall_material);  // throws if the pair has no entry
        for (const model::SpeciesSpec& o : c.species) lib.pair(s.material, o.material);
    }
    const long long n = c.total_particles();
    if (n == 0) throw InputError(f, "species.count", "0", "the case has no particles");
    if (n > max_total_particles)
        throw InputError(f, "species.count", fmt::format("{} in all", n), fmt::format("at most {} particles in all", max_total_particles));
    require_range(f, "feed.rate_per_s", c.feed.rate_per_s, 0.0, 1e9, 1.0, "[1/s]", true);
    if (c.feed.mode == model::FeedMode::holdup) {
        if (c.feed.target_holdup < 1 || c.feed.target_holdup > n)
            throw InputError(f, "feed.target_holdup", fmt::format("{}", c.feed.target_holdup),
                             fmt::format("must be a whole number in [1, {}] (the particles of the case) with mode = \"holdup\"", n));
    } else if (c.feed.target_holdup != 0) {
        throw InputError(f, "feed.target_holdup", fmt::format("{}", c.feed.target_holdup),
                         fmt::format("applies only to mode = \"holdup\" (this case has mode = \"{}\"; 0 = unused)",
                                     model::feed_mode_name(c.feed.mode)));
    }
    // The plane feed inserts the sample at this rate: all of it must be in before the time limit.
    const double insertion_s = static_cast<double>(n) / c.feed.rate_per_s;
    if (c.feed.mode == model::FeedMode::plane && !(insertion_s < c.run.max_time_s))
        throw InputError(f, "feed.rate_per_s", num(c.feed.rate_per_s),
                         fmt::format("inserting {} particles takes {} s, not less than run.max_time_s = {} s", n,
                                     num(insertion_s), num(c.run.max_time_s)));
}

namespace {
bool is_file(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}
// The materials file of a case (MaterialsDefault in dem_case.h says in which order).
std::string materials_of(const TomlDocument& doc, const toml::value& k, const MaterialsDefault& d) {
    const fs::path folder = fs::path(doc.path).parent_path();
    if (has_key(k, "materials")) {
        const std::string v = require_string(doc, k, "case", "materials");
        const fs::path p = (fs::path(v).is_absolute() ? fs::path(v) : folder / v).lexically_normal();
        std::error_code ec;
        if (!fs::exists(p, ec))
            throw InputError(p.string(), "(file)", p.string(),
                             fmt::format("does not exist (named by case.materials = '{}' in {}, read from that file's "
                                         "folder; remove the line to use --materials, --cases or TRIBO_CASES)",
                                         v, doc.path));
        if (!d.option.empty() && !fs::equivalent(p, d.path, ec))
            throw InputError(doc.path, "case.materials", v,
                             fmt::format("names {}, but {} names {}: remove the line to use {}, or leave out {}",
                                         p.string(), d.option, d.path, d.option, d.option));
        return p.string();
    }
    const fs::path beside = (folder / "../materials.toml").lexically_normal();
    if (d.chosen && !d.path.empty()) return d.path;
    if (is_file(beside)) return beside.string();
    if (!d.path.empty() && is_file(d.path)) return d.path;
    throw InputError(doc.path, "case.materials", "",
                     fmt::format("missing, and no materials file was found ({}{}): add materials = \"FILE\" (relative to "
                                 "the case file), or run with --materials FILE, --cases DIR or TRIBO_CASES=DIR",
                                 beside.string(), d.path.empty() ? "" : " or " + d.path));
}
}  // namespace

model::DemCase load_dem_case(const std::string& path, const MaterialsDefault& materials) {
    const TomlDocument doc = parse_toml_file(path);
    model::DemCase c;
    c.path = path;
    reject_unknown_keys(doc, doc.root, "", {"case", "species", "charger", "feed", "run", "charging", "contact", "inputs"});
    const toml::value& k = require_table(doc, doc.root, "", "case");
    reject_unknown_keys(doc, k, "case", {"name", "seed", "materials", "description", "unpublished"});
    c.name = require_string(doc, k, "case", "name");
    c.seed = static_cast<std::uint64_t>(require_integer(doc, k, "case", "seed", 0, model::max_seed));
    c.materials_path = materials_of(doc, k, materials);

    if (!has_key(doc.root, "species") || !doc.root.at("species").is_array())
        throw InputError(path, "species", "", "missing: give each species as a [[species]] table");
    const auto& arr = doc.root.at("species").as_array();
    // Species are the material and size classes of a feed (the paper's samples have one or two, a
    // size distribution a few dozen classes); the pair parameters and the checks of every pair grow
    // as their square: 256 species are 65 536 pairs.
    constexpr std::size_t max_species = 256;
    if (arr.size() > max_species)
        throw InputError(path, "species", fmt::format("{} [[species]] tables", arr.size()), fmt::format("a case holds at most {} species", max_species));
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string where = fmt::format("species[{}]", i);
        const toml::value& t = arr[i];
        reject_unknown_keys(doc, t, where, {"name", "material", "radius_mm", "count", "initial_charge_C"});
        model::SpeciesSpec s;
        s.material = require_string(doc, t, where, "material");
        s.radius_m = require_number(doc, t, where, "radius_mm") * 1e-3;
        s.count = require_integer(doc, t, where, "count", 0, max_total_particles);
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
                             "wall_material", "baffle_surface", "baffle_mesh_step_deg", "baffle_segments",
                             "segment_angle_deg", "segment_gap_mm"});
        model::ChargerSpec& ch = c.charger;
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
        mm("segment_gap_mm", ch.segment_gap_m);
        if (has_key(t, "baffle_segments"))
            ch.baffle_segments = static_cast<int>(require_integer(doc, t, "charger", "baffle_segments", 1, max_baffle_segments));
        ch.segment_angle_deg = optional_number(doc, t, "charger", "segment_angle_deg", ch.segment_angle_deg);
        if (has_key(t, "wall_material")) ch.wall_material = require_string(doc, t, "charger", "wall_material");
        if (has_key(t, "baffle_surface")) {
            ch.baffle_surface = require_string(doc, t, "charger", "baffle_surface");
            if (ch.baffle_surface != "helicoid" && ch.baffle_surface != "mesh")
                throw InputError(path, "charger.baffle_surface", ch.baffle_surface, "expected helicoid or mesh");
        }
        ch.baffle_mesh_step_deg = optional_number(doc, t, "charger", "baffle_mesh_step_deg", ch.baffle_mesh_step_deg);
    }
    if (has_key(doc.root, "feed")) {
        const toml::value& t = require_table(doc, doc.root, "", "feed");
        reject_unknown_keys(doc, t, "feed",
                            {"mode", "rate_per_s", "inlet_speed_m_s", "inlet_lateral_speed_m_s", "inlet_position",
                             "stream_height_mm", "target_holdup", "region_solid_fraction"});
        if (has_key(t, "mode")) {
            const std::string mode = require_string(doc, t, "feed", "mode");
            if (mode == "plane") c.feed.mode = model::FeedMode::plane;
            else if (mode == "region") c.feed.mode = model::FeedMode::region;
            else if (mode == "holdup") c.feed.mode = model::FeedMode::holdup;
            else throw InputError(path, "feed.mode", mode, "expected \"plane\", \"region\" or \"holdup\"");
        }
        c.feed.rate_per_s = optional_number(doc, t, "feed", "rate_per_s", c.feed.rate_per_s);
        c.feed.inlet_speed_m_s = optional_number(doc, t, "feed", "inlet_speed_m_s", c.feed.inlet_speed_m_s);
        c.feed.inlet_lateral_speed_m_s =
            optional_number(doc, t, "feed", "inlet_lateral_speed_m_s", c.feed.inlet_lateral_speed_m_s);
        if (has_key(t, "inlet_position")) {
            const std::string pos = require_string(doc, t, "feed", "inlet_position");
            if (pos != "uniform")
                throw InputError(path, "feed.inlet_position", pos,
                                 "expected \"uniform\" (centres uniform by area over the free cross-section)");
        }
        if (has_key(t, "stream_height_mm")) c.feed.stream_height_m = require_number(doc, t, "feed", "stream_height_mm") * 1e-3;
        if (has_key(t, "target_holdup")) c.feed.target_holdup = require_integer(doc, t, "feed", "target_holdup", 0, max_total_particles);
        c.feed.region_solid_fraction = optional_number(doc, t, "feed", "region_solid_fraction", c.feed.region_solid_fraction);
    }
    // The slab above the inlet plane: by default the whole collar (dem/run/insertion.h).
    if (!has_key(doc.root, "feed") || !has_key(doc.root.at("feed"), "stream_height_mm"))
        c.feed.stream_height_m = c.charger.collar_height_above_inlet_m;
    if (has_key(doc.root, "run")) {
        const toml::value& t = require_table(doc, doc.root, "", "run");
        reject_unknown_keys(doc, t, "run", {"dt_s", "max_time_s", "holdup_interval_s", "vtk_every_steps", "impact_speed_bound_m_s",
                                            "stall_time_s"});
        c.run.dt_s = optional_number(doc, t, "run", "dt_s", c.run.dt_s);
        c.run.max_time_s = optional_number(doc, t, "run", "max_time_s", c.run.max_time_s);
        c.run.holdup_interval_s = optional_number(doc, t, "run", "holdup_interval_s", c.run.holdup_interval_s);
        if (has_key(t, "vtk_every_steps"))
            c.run.vtk_every_steps = require_integer(doc, t, "run", "vtk_every_steps", 0, std::int64_t(1) << 53);
        c.run.impact_speed_bound_m_s = optional_number(doc, t, "run", "impact_speed_bound_m_s", c.run.impact_speed_bound_m_s);
        c.run.stall_time_s = optional_number(doc, t, "run", "stall_time_s", c.run.stall_time_s);
    }
    if (has_key(doc.root, "charging")) {
        const toml::value& t = require_table(doc, doc.root, "", "charging");
        reject_unknown_keys(doc, t, "charging", {"species_parameters", "pair_parameters", "channels", "near_field",
                                                 "near_field_cutoff_mm", "baffle_images", "tube_images",
                                                 "electrostatic_forces", "force_update_steps", "pp_kappa"});
        c.charging.tube_images = optional_bool(doc, t, "charging", "tube_images", false);
        c.charging.electrostatic_forces = optional_bool(doc, t, "charging", "electrostatic_forces", false);
        if (has_key(t, "force_update_steps"))
            c.charging.force_update_steps = require_integer(doc, t, "charging", "force_update_steps", 1, 1'000'000'000);
        c.charging.near_field = optional_bool(doc, t, "charging", "near_field", true);
        c.charging.baffle_images = optional_bool(doc, t, "charging", "baffle_images", true);
        c.charging.near_field_cutoff_m =
            optional_number(doc, t, "charging", "near_field_cutoff_mm", c.charging.near_field_cutoff_m * 1e3) * 1e-3;
        auto resolve = [&](const std::string& key) {
            const std::string v = require_string(doc, t, "charging", key);
            const fs::path p = fs::path(v).is_absolute() ? fs::path(v) : fs::path(path).parent_path() / v;
            return p.lexically_normal().string();
        };
        if (has_key(t, "pp_kappa")) {
            c.charging.pp_kappa = require_string(doc, t, "charging", "pp_kappa");
            if (c.charging.pp_kappa != "paper" && c.charging.pp_kappa != "area_consistent")
                throw InputError(path, "charging.pp_kappa", c.charging.pp_kappa, "expected paper or area_consistent");
        }
        c.charging.enabled = true;
        c.charging.species_parameters = resolve("species_parameters");
        c.charging.pair_parameters = has_key(t, "pair_parameters") ? resolve("pair_parameters") : "";
        if (has_key(t, "channels")) {
            const toml::value& ch = t.at("channels");
            if (!ch.is_array() || ch.as_array().empty())
                throw InputError(path, "charging.channels", toml_text(ch), "must list channels, e.g. [\"min\", \"avg\", \"max\"]");
            if (ch.as_array().size() > 3)
                throw InputError(path, "charging.channels", fmt::format("{} channels", ch.as_array().size()), "names each of min, avg and max at most once");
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
    if (has_key(doc.root, "contact")) {
        const toml::value& t = require_table(doc, doc.root, "", "contact");
        reject_unknown_keys(doc, t, "contact", {"shear_dashpot", "wall_curvature"});
        if (has_key(t, "wall_curvature")) {
            c.contact.wall_curvature = require_string(doc, t, "contact", "wall_curvature");
            if (c.contact.wall_curvature != "flat" && c.contact.wall_curvature != "curved")
                throw InputError(path, "contact.wall_curvature", c.contact.wall_curvature, "expected flat or curved");
        }
        if (has_key(t, "shear_dashpot")) {
            c.contact.shear_dashpot = require_string(doc, t, "contact", "shear_dashpot");
            const std::string& v = c.contact.shear_dashpot;
            if (v != "while_sticking" && v != "while_slipping" && v != "always" && v != "never")
                throw InputError(path, "contact.shear_dashpot", v, "expected while_sticking, while_slipping, always or never");
        }
    }
    const MaterialLibrary lib = MaterialLibrary::load(c.materials_path);
    // The declared unpublished inputs: their values go into the case (and, for materials, into
    // case_library), each recorded with its origin.
    std::map<std::string, double> given;
    if (has_key(doc.root, "inputs")) {
        const toml::value& t = require_table(doc, doc.root, "", "inputs");
        for (const std::string& key : sorted_keys(t)) {
            const toml::value& v = t.at(key);
            if (v.is_string()) {
                given[key] = std::numeric_limits<double>::quiet_NaN();  // a reading: resolved below by name
            } else {
                given[key] = require_number(doc, t, "inputs", key);
            }
        }
    }
    if (has_key(k, "unpublished")) {
        const std::string v = require_string(doc, k, "case", "unpublished");
        const fs::path p = fs::path(v).is_absolute() ? fs::path(v) : fs::path(path).parent_path() / v;
        const model::DeclaredInputs decl = load_declared_inputs(p.lexically_normal().string());
        for (auto& [key, value] : given) {
            const model::DeclaredInput* d = find_input(decl, key);
            const toml::value& tv = doc.root.at("inputs").at(key);
            if (d && d->categorical() != tv.is_string())
                throw InputError(path, "inputs." + key, toml_text(tv),
                                 d->categorical() ? "a reading: give one of its choices as a string" : "must be a number");
            if (d && d->categorical()) {
                std::size_t idx = 0;
                while (idx < d->choices.size() && d->choices[idx] != tv.as_string().str) ++idx;
                if (idx == d->choices.size()) throw InputError(path, "inputs." + key, tv.as_string().str, "is not one of the declared choices");
                value = static_cast<double>(idx);
            }
        }
        apply_declared_inputs(c, decl, lib, given, path);
    } else if (!given.empty()) {
        throw InputError(path, "inputs." + given.begin()->first, "", "an [inputs] table needs [case] unpublished = \"...\"");
    }
    validate(c, case_library(c));
    return c;
}

std::string resolved_toml(const model::DemCase& dem_case) {
    const auto& [path, name, seed, materials_path, species, charger, feed, run, charging, contact, unpublished_path,
                 inputs] = dem_case;
    std::string s = "# resolved case: every value in force, defaults included (SI in names)\n";
    s += fmt::format("[case]\nname = {}\nseed = {}\nsource_file = {}\nmaterials = {}\n", toml_string(name), seed,
                     toml_string(path), toml_string(materials_path));
    if (!unpublished_path.empty()) s += fmt::format("unpublished = {}\n", toml_string(unpublished_path));
    s += "\n";
    for (const model::SpeciesSpec& sp : species)
        s += fmt::format("[[species]]\nname = {}\nmaterial = {}\nradius_mm = {}\ncount = {}\n{}\n", toml_string(sp.name),
                         toml_string(sp.material), sp.radius_m * 1e3, sp.count,
                         sp.has_initial_charge ? fmt::format("initial_charge_C = {}\n", sp.initial_charge_C) : "");
    const model::ChargerSpec& c = charger;
    s += fmt::format("[charger]\nbaffle = {}\npitch_angle_deg = {}\nbaffle_height_mm = {}\nbaffle_thickness_mm = {}\n"
                     "tube_inner_diameter_mm = {}\ntube_length_below_baffle_mm = {}\ninlet_height_above_baffle_mm = {}\n"
                     "collar_height_above_inlet_mm = {}\nwall_material = {}\nbaffle_surface = {}\nbaffle_mesh_step_deg = {}\n"
                     "baffle_segments = {}\nsegment_angle_deg = {}\nsegment_gap_mm = {}\n\n",
                     c.baffle, c.pitch_angle_deg, c.baffle_height_m * 1e3, c.baffle_thickness_m * 1e3,
                     c.tube_inner_diameter_m * 1e3, c.tube_length_below_baffle_m * 1e3,
                     c.inlet_height_above_baffle_m * 1e3, c.collar_height_above_inlet_m * 1e3, toml_string(c.wall_material),
                     toml_string(c.baffle_surface), c.baffle_mesh_step_deg, c.baffle_segments, c.segment_angle_deg,
                     c.segment_gap_m * 1e3);
    s += fmt::format("[feed]\nmode = {}\nrate_per_s = {}\ninlet_speed_m_s = {}\ninlet_lateral_speed_m_s = {}\n"
                     "inlet_position = {}\nstream_height_mm = {}\ntarget_holdup = {}\nregion_solid_fraction = {}\n\n",
                     toml_string(model::feed_mode_name(feed.mode)), feed.rate_per_s, feed.inlet_speed_m_s,
                     feed.inlet_lateral_speed_m_s, toml_string(model::inlet_position_name(feed.inlet_position)),
                     feed.stream_height_m * 1e3, feed.target_holdup, feed.region_solid_fraction);
    if (charging.enabled) {
        s += fmt::format("[charging]\nspecies_parameters = {}\npair_parameters = {}\nchannels = [",
                         toml_string(charging.species_parameters), toml_string(charging.pair_parameters));
        for (std::size_t k = 0; k < charging.channels.size(); ++k) s += (k ? ", " : "") + toml_string(charging.channels[k]);
        s += fmt::format("]\nnear_field = {}\nnear_field_cutoff_mm = {}\nbaffle_images = {}\ntube_images = {}\n"
                         "electrostatic_forces = {}\nforce_update_steps = {}\npp_kappa = {}\n",
                         charging.near_field, charging.near_field_cutoff_m * 1e3, charging.baffle_images,
                         charging.tube_images, charging.electrostatic_forces, charging.force_update_steps,
                         toml_string(charging.pp_kappa));
        // Derived before the run, not read back: the ratio each species' kappa_c,PP was scaled by.
        for (const auto& [species_name, ratio] : charging.pp_self_area_ratio)
            s += fmt::format("# pp_self_area_ratio {} = {:.6g} (dA_paper / dA_ours, Eq. 19 over the apparatus collision)\n",
                             species_name, ratio);
        s += "\n";
    }
    s += fmt::format("[contact]\nshear_dashpot = {}\nwall_curvature = {}\n\n", toml_string(contact.shear_dashpot),
                     toml_string(contact.wall_curvature));
    if (!inputs.empty()) {
        // Every declared unpublished input in force, with where its value came from.
        const model::DeclaredInputs decl = load_declared_inputs(unpublished_path);
        s += "[inputs]\n";
        for (const model::InputValue& v : inputs) {
            const model::DeclaredInput* d = find_input(decl, v.name);
            // A value changed after loading (a study's feed-rate run) is the one the run used.
            const std::optional<double> now = case_value(dem_case, v.target);
            const bool changed = now && *now != v.value;
            const double used = changed ? *now : v.value;
            const std::string value = d && d->categorical() ? toml_string(input_value_text(*d, used)) : fmt::format("{}", used);
            s += fmt::format("{} = {}  # {} [{}]: {}\n", toml_string(v.name), value, v.target, d ? d->unit : "?",
                             changed ? "set by the command or study after loading" : v.origin);
        }
        s += "\n";
    }
    s += fmt::format("[run]\ndt_s = {}\nmax_time_s = {}\nholdup_interval_s = {}\nvtk_every_steps = {}\n"
                     "impact_speed_bound_m_s = {}\nstall_time_s = {}\n",
                     run.dt_s, run.max_time_s, run.holdup_interval_s, run.vtk_every_steps, run.impact_speed_bound_m_s,
                     run.stall_time_s);
    return s;
}

}  // namespace tribo::input
