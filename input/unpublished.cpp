#include "input/unpublished.h"

#include "input/toml_access.h"
#include "model/input_error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace tribo::input {

namespace {

std::string num(double v) { return fmt::format("{}", v); }

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string part; std::getline(in, part, sep);) out.push_back(part);
    return out;
}

// charging.wall_area_factor.<M>: the wall-area ratio's factor for the species of material M.
const std::string kWallFactor = "charging.wall_area_factor.";

// feed.target_holdup: a count (the case holds a whole number), and only a holdup feed has one:
// a case fed otherwise holds 0 and does not record the input unless a study sets it.
const std::string kHoldup = "feed.target_holdup";

// The numeric fields of a case a declared input may act on (SI).
double* case_field(model::DemCase& c, const std::string& target) {
    if (target == "feed.rate_per_s") return &c.feed.rate_per_s;
    if (target == "feed.inlet_lateral_speed_m_s") return &c.feed.inlet_lateral_speed_m_s;
    if (target == "charger.baffle_thickness_m") return &c.charger.baffle_thickness_m;
    if (target == "charger.collar_height_above_inlet_m") return &c.charger.collar_height_above_inlet_m;
    if (target == "charger.tube_length_below_baffle_m") return &c.charger.tube_length_below_baffle_m;
    if (target == "charging.wall_area_ratio") return &c.charging.wall_area_ratio;
    if (target.rfind(kWallFactor, 0) == 0 && target.size() > kWallFactor.size())
        return &c.charging.wall_area_factor[target.substr(kWallFactor.size())];
    return nullptr;
}

// The value a case holds at a numeric target, or none (a material, pair or reading target).
std::optional<double> numeric_of(const model::DemCase& c, const std::string& target) {
    if (target == kHoldup) return static_cast<double>(c.feed.target_holdup);
    if (target.rfind(kWallFactor, 0) == 0 && target.size() > kWallFactor.size()) {
        const auto it = c.charging.wall_area_factor.find(target.substr(kWallFactor.size()));
        return it == c.charging.wall_area_factor.end() ? 1.0 : it->second;  // no factor: the ratio alone (model/dem_case.h)
    }
    if (const double* f = case_field(const_cast<model::DemCase&>(c), target)) return *f;  // read only: no other target inserts
    return std::nullopt;
}

// Writes a numeric target and returns the value now held: a count is rounded to a whole number.
// The feed's fallback slab defaults to the whole collar (the loader's default, dem/run/insertion.h):
// a slab that filled the collar follows a new collar height, or a lower collar would leave it
// taller than the collar and the case invalid.
double set_numeric(model::DemCase& c, const std::string& target, double value) {
    if (target == kHoldup) {
        c.feed.target_holdup = std::llround(value);
        return static_cast<double>(c.feed.target_holdup);
    }
    double* field = case_field(c, target);
    if (target == "charger.collar_height_above_inlet_m" && c.feed.stream_height_m == *field) c.feed.stream_height_m = value;
    *field = value;
    return value;
}

// The names a reading's target accepts (none: not a reading).
std::set<std::string> allowed_choices(const std::string& target) {
    if (target == "contact.shear_dashpot") return {"while_sticking", "while_slipping", "always", "never"};
    if (target == "contact.wall_curvature") return {"flat", "curved"};
    if (target == "charging.pp_kappa") return {"paper", "area_consistent"};
    if (target == "feed.mode") return {"plane", "region", "holdup"};  // holdup needs feed.target_holdup too
    return {};
}
bool is_reading(const std::string& target) { return !allowed_choices(target).empty(); }

// A reading's value in the case, by name.
std::string reading_of(const model::DemCase& c, const std::string& target) {
    if (target == "contact.shear_dashpot") return c.contact.shear_dashpot;
    if (target == "contact.wall_curvature") return c.contact.wall_curvature;
    if (target == "charging.pp_kappa") return c.charging.pp_kappa;
    return model::feed_mode_name(c.feed.mode);  // feed.mode
}

void set_reading(model::DemCase& c, const std::string& target, const std::string& name) {
    if (target == "contact.shear_dashpot") c.contact.shear_dashpot = name;
    if (target == "contact.wall_curvature") c.contact.wall_curvature = name;
    if (target == "charging.pp_kappa") c.charging.pp_kappa = name;
    if (target == "feed.mode")
        c.feed.mode = name == "region" ? model::FeedMode::region : name == "holdup" ? model::FeedMode::holdup : model::FeedMode::plane;
}

// Whether `target` names something a case can hold; `why` says what is wrong otherwise.
bool known_target(const std::string& target, std::string& why) {
    model::DemCase probe;
    if (numeric_of(probe, target) || is_reading(target)) return true;
    const auto parts = split(target, '.');
    if (parts.size() == 3 && parts[0] == "material" && parts[2] == "youngs_modulus_Pa") return true;
    if (parts.size() == 4 && parts[0] == "pair" && (parts[3] == "restitution" || parts[3] == "friction")) return true;
    why = "unknown target (known: material.<M>.youngs_modulus_Pa, pair.<A>.<B>.restitution|friction, feed.rate_per_s, "
          "feed.inlet_lateral_speed_m_s, feed.target_holdup, charger.baffle_thickness_m, charger.collar_height_above_inlet_m, charger.tube_length_below_baffle_m, "
          "charging.wall_area_ratio, charging.wall_area_factor.<M>, charging.pp_kappa, feed.mode, contact.shear_dashpot, "
          "contact.wall_curvature)";
    return false;
}

}  // namespace

std::optional<double> case_value(const model::DemCase& c, const std::string& target) {
    return numeric_of(c, target);
}

const model::DeclaredInput* find_input(const model::DeclaredInputs& decl, const std::string& name) {
    for (const model::DeclaredInput& d : decl.inputs)
        if (d.name == name) return &d;
    return nullptr;
}

std::string input_value_text(const model::DeclaredInput& d, double value) {
    if (d.categorical()) {
        const auto k = static_cast<std::size_t>(value);
        return k < d.choices.size() ? d.choices[k] : num(value);
    }
    return num(value);
}

model::DeclaredInputs load_declared_inputs(const std::string& path) {
    const TomlDocument doc = parse_toml_file(path);
    model::DeclaredInputs out;
    out.path = path;
    reject_unknown_keys(doc, doc.root, "", {"input"});
    if (!has_key(doc.root, "input") || !doc.root.at("input").is_array())
        throw InputError(path, "input", "", "missing: declare each input as an [[input]] table");
    const auto& arr = doc.root.at("input").as_array();
    std::set<std::string> names, targets;
    for (std::size_t i = 0; i < arr.size(); ++i) {
        const std::string where = fmt::format("input[{}]", i);
        const toml::value& t = arr[i];
        if (!t.is_table()) throw InputError(path, where, toml_text(t), "must be a table");
        reject_unknown_keys(doc, t, where,
                            {"name", "target", "unit", "scale", "low", "high", "default", "choices", "default_source",
                             "range_source"});
        model::DeclaredInput d;
        d.name = require_string(doc, t, where, "name");
        if (d.name.empty() || d.name.find_first_of(" \t\"'=[]#") != std::string::npos)
            throw InputError(path, where + ".name", d.name, "must be a non-empty name without spaces, quotes, '=', brackets or '#'");
        if (!names.insert(d.name).second) throw InputError(path, where + ".name", d.name, "declared twice");
        d.target = require_string(doc, t, where, "target");
        std::string why;
        if (!known_target(d.target, why)) throw InputError(path, where + ".target", d.target, why);
        if (!targets.insert(d.target).second) throw InputError(path, where + ".target", d.target, "a second input acts on it");
        d.default_source = require_string(doc, t, where, "default_source");
        d.range_source = require_string(doc, t, where, "range_source");
        if (is_reading(d.target)) {
            if (!has_key(t, "choices") || !t.at("choices").is_array() || t.at("choices").as_array().size() < 2)
                throw InputError(path, where + ".choices", has_key(t, "choices") ? toml_text(t.at("choices")) : "",
                                 "a reading needs at least two choices");
            for (const toml::value& v : t.at("choices").as_array()) {
                const std::string ch = v.is_string() ? v.as_string().str : toml_text(v);
                const std::set<std::string> allowed = allowed_choices(d.target);
                if (!allowed.count(ch)) {
                    std::string list;
                    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
                    throw InputError(path, where + ".choices", ch, "expected one of " + list);
                }
                d.choices.push_back(ch);
            }
            d.unit = "-";
            d.low = 0.0;
            d.high = static_cast<double>(d.choices.size() - 1);
            if (has_key(t, "default")) {
                const std::string v = require_string(doc, t, where, "default");
                std::size_t k = 0;
                while (k < d.choices.size() && d.choices[k] != v) ++k;
                if (k == d.choices.size()) throw InputError(path, where + ".default", v, "is not one of the choices");
                d.default_value = static_cast<double>(k);
            }
            for (const char* key : {"low", "high", "scale"})
                if (has_key(t, key)) throw InputError(path, join_key(where, key), toml_text(t.at(key)), "a reading has choices, not a range");
        } else {
            if (has_key(t, "choices")) throw InputError(path, where + ".choices", toml_text(t.at("choices")), "only a reading has choices");
            d.unit = require_string(doc, t, where, "unit");
            const std::string scale = has_key(t, "scale") ? require_string(doc, t, where, "scale") : "linear";
            if (scale != "linear" && scale != "log") throw InputError(path, where + ".scale", scale, "expected linear or log");
            d.log_scale = scale == "log";
            d.low = require_number(doc, t, where, "low");
            d.high = require_number(doc, t, where, "high");
            if (!std::isfinite(d.low)) throw InputError(path, where + ".low", num(d.low), "must be finite");
            if (!std::isfinite(d.high)) throw InputError(path, where + ".high", num(d.high), "must be finite");
            if (!(d.low < d.high))
                throw InputError(path, where + ".low", num(d.low), fmt::format("must be below high = {}", num(d.high)));
            if (d.log_scale && !(d.low > 0.0))
                throw InputError(path, where + ".low", num(d.low), "a log-scale range must be positive");
            if (has_key(t, "default")) {
                const double v = require_number(doc, t, where, "default");
                if (!(v >= d.low && v <= d.high))
                    throw InputError(path, where + ".default", num(v), fmt::format("outside the range [{}, {}]", num(d.low), num(d.high)));
                d.default_value = v;
            }
        }
        out.inputs.push_back(d);
    }
    return out;
}

void apply_declared_inputs(model::DemCase& c, const model::DeclaredInputs& decl, const MaterialLibrary& lib,
                           const std::map<std::string, double>& given, const std::string& given_source) {
    for (const auto& [name, value] : given)
        if (!find_input(decl, name))
            throw InputError(given_source, "inputs." + name, num(value), "not a declared input of " + decl.path);
    c.unpublished_path = decl.path;
    c.inputs.clear();
    for (const model::DeclaredInput& d : decl.inputs) {
        model::InputValue v{d.name, d.target, 0.0, ""};
        const auto parts = split(d.target, '.');
        if (d.target.rfind(kWallFactor, 0) == 0 && !lib.has_material(d.target.substr(kWallFactor.size())))
            continue;  // a material this library does not hold: nothing to act on
        const std::optional<double> held = numeric_of(c, d.target);
        const bool choice = is_reading(d.target);
        const bool holdup = d.target == kHoldup;
        if (holdup && c.feed.mode != model::FeedMode::holdup && !given.count(d.name)) continue;  // no hold-up to keep
        // The value where the target lives today (the case, or the materials file).
        double current = 0.0;
        std::string home = "case file";
        if (held) {
            current = *held;
            if (holdup && current == 0.0 && !given.count(d.name))
                throw InputError(given_source, "inputs." + d.name, "", "a holdup feed needs its count: give " + d.name +
                                 " in [inputs] or feed.target_holdup");
        } else if (choice) {
            std::size_t k = 0;
            const std::string now = reading_of(c, d.target);
            while (k < d.choices.size() && d.choices[k] != now) ++k;
            if (k == d.choices.size())
                throw InputError(decl.path, d.name + ".choices", now, "the case's reading is not among the declared choices");
            current = static_cast<double>(k);
        } else if (parts[0] == "material") {
            if (!lib.has_material(parts[1])) continue;  // a material this library does not hold: nothing to act on
            current = lib.material(parts[1]).youngs_modulus_Pa;
            home = "materials file";
        } else {
            if (!lib.has_material(parts[1]) || !lib.has_material(parts[2])) continue;
            const PairProperties p = lib.pair(parts[1], parts[2]);
            current = parts[3] == "restitution" ? p.restitution : p.friction;
            home = "materials file";
        }
        if (auto it = given.find(d.name); it != given.end()) {
            v.value = it->second;
            v.origin = "case [inputs]";
            const bool in_range = d.categorical() ? (v.value == std::floor(v.value) && v.value >= 0 && v.value <= d.high)
                                                  : (v.value >= d.low && v.value <= d.high);
            if (!std::isfinite(v.value) || !in_range)
                throw InputError(given_source, "inputs." + d.name, num(v.value),
                                 fmt::format("outside the declared range [{}, {}] of {}", num(d.low), num(d.high), decl.path));
        } else if (d.default_value) {
            v.value = *d.default_value;
            v.origin = "declared default";
        } else {
            v.value = current;
            v.origin = home;
            // A default that lives elsewhere must still lie in the declared range, or the
            // declaration and the value disagree about what is plausible.
            if (!d.categorical() && !(v.value >= d.low && v.value <= d.high))
                throw InputError(decl.path, d.name, num(v.value),
                                 fmt::format("the {} value lies outside the declared range [{}, {}]", home, num(d.low), num(d.high)));
        }
        if (held) v.value = set_numeric(c, d.target, v.value);
        if (choice) set_reading(c, d.target, d.choices[static_cast<std::size_t>(v.value)]);
        c.inputs.push_back(v);
    }
}

MaterialLibrary case_library(const model::DemCase& c) {
    MaterialLibrary lib = MaterialLibrary::load(c.materials_path);
    const std::string source = c.unpublished_path.empty() ? c.path : c.unpublished_path;
    for (const model::InputValue& v : c.inputs) {
        const auto parts = split(v.target, '.');
        if (parts[0] == "material") lib.set_youngs_modulus(parts[1], v.value, source, v.name);
        if (parts[0] == "pair" && parts[3] == "restitution") lib.set_pair_restitution(parts[1], parts[2], v.value, source, v.name);
        if (parts[0] == "pair" && parts[3] == "friction") lib.set_pair_friction(parts[1], parts[2], v.value, source, v.name);
    }
    return lib;
}

void set_input(model::DemCase& c, const model::DeclaredInputs& decl, const std::string& name, double value,
               const std::string& source) {
    const model::DeclaredInput* d = find_input(decl, name);
    if (!d) throw InputError(source, name, num(value), "not a declared input of " + decl.path);
    // A reading's value is the index of its choice (input_value_text names it).
    const bool in_range = d->categorical() ? value == std::floor(value) && value >= 0 && value <= d->high
                                           : value >= d->low && value <= d->high;
    if (!in_range && d->categorical())
        throw InputError(source, name, num(value), fmt::format("a reading's choice index must be a whole number in [0, {}]", num(d->high)));
    if (!in_range)
        throw InputError(source, name, num(value), fmt::format("outside the declared range [{}, {}]", num(d->low), num(d->high)));
    if (c.unpublished_path.empty())
        throw InputError(source, name, num(value), "the case does not record this input (no [case] unpublished?)");
    auto it = std::find_if(c.inputs.begin(), c.inputs.end(), [&](const model::InputValue& v) { return v.name == name; });
    if (it == c.inputs.end()) {  // declared but not recorded: a hold-up count of a case fed otherwise until now
        c.inputs.push_back({d->name, d->target, value, source});
        it = c.inputs.end() - 1;
    }
    model::InputValue& v = *it;
    v.value = numeric_of(c, d->target) ? set_numeric(c, d->target, value) : value;
    v.origin = source;
    if (d->categorical()) set_reading(c, d->target, d->choices[static_cast<std::size_t>(v.value)]);
}

InputOverlay load_input_overlay(const std::string& path, const model::DeclaredInputs& decl) {
    const TomlDocument doc = parse_toml_file(path);
    reject_unknown_keys(doc, doc.root, "", {"inputs", "ci95_low", "ci95_high"});
    InputOverlay o;
    o.path = path;
    auto table = [&](const std::string& name, std::map<std::string, double>& out) {
        if (!has_key(doc.root, name)) return;
        const toml::value& t = require_table(doc, doc.root, "", name);
        for (const std::string& key : sorted_keys(t)) {
            const model::DeclaredInput* d = find_input(decl, key);
            if (!d) throw InputError(path, name + "." + key, toml_text(t.at(key)), "not a declared input of " + decl.path);
            if (d->categorical()) {
                // A reading, by the name of its choice, in [inputs] only (it has no CI).
                const toml::value& tv = t.at(key);
                if (name != "inputs" || !tv.is_string())
                    throw InputError(path, name + "." + key, toml_text(tv),
                                     name != "inputs" ? "a reading has no CI" : "a reading: give one of its choices as a string");
                std::size_t idx = 0;
                while (idx < d->choices.size() && d->choices[idx] != tv.as_string().str) ++idx;
                if (idx == d->choices.size()) throw InputError(path, name + "." + key, tv.as_string().str, "is not one of the declared choices");
                out[key] = static_cast<double>(idx);
                continue;
            }
            const double v = require_number(doc, t, name, key);
            if (!(v >= d->low && v <= d->high))
                throw InputError(path, name + "." + key, num(v), fmt::format("outside the declared range [{}, {}]", num(d->low), num(d->high)));
            out[key] = v;
        }
    };
    if (!has_key(doc.root, "inputs")) throw InputError(path, "inputs", "", "missing: give the values as an [inputs] table");
    table("inputs", o.values);
    table("ci95_low", o.ci95_low);
    table("ci95_high", o.ci95_high);
    for (const auto& [name, lo] : o.ci95_low) {
        const auto v = o.values.find(name);
        if (v == o.values.end() || lo > v->second)
            throw InputError(path, "ci95_low." + name, num(lo), "needs a value in [inputs] at or above it");
    }
    for (const auto& [name, hi] : o.ci95_high) {
        const auto v = o.values.find(name);
        if (v == o.values.end() || hi < v->second)
            throw InputError(path, "ci95_high." + name, num(hi), "needs a value in [inputs] at or below it");
    }
    return o;
}

}  // namespace tribo::input
