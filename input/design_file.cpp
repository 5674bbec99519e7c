#include "input/design_file.h"

#include "input/toml_access.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace tribo::input {

namespace fs = std::filesystem;

const std::vector<VariableInfo>& design_variables() {
    // The widest ranges a file may give: a laboratory or pilot charger of the paper's kind
    // (Section 3: a 19 mm tube, a 45 mm baffle, 46 particles/s); each case is then checked by the
    // case loader's own bounds (input/dem_case.cpp) at every design point.
    static const std::vector<VariableInfo> v{
        {"pitch_deg", "deg", 1.0, 30.0, 1080.0},
        {"tube_inner_diameter_mm", "mm", 1e-3, 5.0, 200.0},
        {"baffle_length_mm", "mm", 1e-3, 5.0, 1000.0},
        {"baffle_thickness_mm", "mm", 1e-3, 0.1, 20.0},
        {"baffle_segments", "", 1.0, 1.0, 10.0},
        {"segment_angle_deg", "deg", 1.0, 0.0, 180.0},
        {"inlet_height_mm", "mm", 1e-3, 0.0, 200.0},
        {"feed_rate_per_s", "1/s", 1.0, 0.1, 10000.0},
    };
    return v;
}

namespace {

const VariableInfo* variable_info(const std::string& name) {
    for (const VariableInfo& v : design_variables())
        if (name == v.name) return &v;
    return nullptr;
}

std::string names_of(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
    return s;
}

double whole_in(const TomlDocument& doc, const toml::value& t, const std::string& where, const std::string& key, double lo, double hi) {
    const double v = require_number(doc, t, where, key);
    if (!(v >= lo && v <= hi) || v != std::floor(v))
        throw InputError(doc.path, join_key(where, key), toml_text(toml::find(t, key)),
                         fmt::format("must be a whole number in [{}, {}]", lo, hi));
    return v;
}

model::DesignVariable load_variable(const TomlDocument& doc, const toml::value& t, const std::string& name) {
    const std::string where = "variables." + name;
    const VariableInfo* info = variable_info(name);
    if (!info) {
        std::vector<std::string> known;
        for (const VariableInfo& v : design_variables()) known.push_back(v.name);
        throw InputError(doc.path, where, name, "not a design variable (known: " + names_of(known) + ")");
    }
    model::DesignVariable v;
    v.name = name;
    const std::string kind = require_string(doc, t, where, "kind");
    auto check_value = [&](double x, const std::string& key, const std::string& text) {
        if (!(x >= info->lo && x <= info->hi))
            throw InputError(doc.path, join_key(where, key), text, fmt::format("must lie in [{}, {}] {}", info->lo, info->hi, info->unit));
        if (name == "baffle_segments" && x != std::floor(x)) throw InputError(doc.path, join_key(where, key), text, "must be a whole number");
        return x * info->to_si;
    };
    if (kind == "continuous" || kind == "integer") {
        reject_unknown_keys(doc, t, where, {"kind", "min", "max"});
        v.kind = kind == "integer" ? model::VariableKind::integer : model::VariableKind::continuous;
        if (name == "baffle_segments" && v.kind == model::VariableKind::continuous)
            throw InputError(doc.path, join_key(where, "kind"), kind, "the segment count is integer or choice");
        const double lo = require_number(doc, t, where, "min"), hi = require_number(doc, t, where, "max");
        if (v.kind == model::VariableKind::integer && (lo != std::floor(lo) || hi != std::floor(hi)))
            throw InputError(doc.path, join_key(where, "min"), toml_text(toml::find(t, "min")), "an integer variable has whole ends");
        v.min = check_value(lo, "min", toml_text(toml::find(t, "min")));
        v.max = check_value(hi, "max", toml_text(toml::find(t, "max")));
        if (!(v.max > v.min)) throw InputError(doc.path, join_key(where, "max"), toml_text(toml::find(t, "max")), "must exceed min");
    } else if (kind == "choice") {
        reject_unknown_keys(doc, t, where, {"kind", "values"});
        v.kind = model::VariableKind::choice;
        const toml::value& arr = toml::find(t, "values");
        if (!arr.is_array() || arr.as_array().size() < 2 || arr.as_array().size() > 64)
            throw InputError(doc.path, join_key(where, "values"), toml_text(arr), "must be an array of 2 to 64 numbers");
        for (const toml::value& x : arr.as_array()) {
            if (!x.is_integer() && !x.is_floating())
                throw InputError(doc.path, join_key(where, "values"), toml_text(x), "must be a number");
            v.values.push_back(check_value(x.is_integer() ? static_cast<double>(x.as_integer()) : x.as_floating(), "values", toml_text(x)));
        }
        std::vector<double> sorted = v.values;
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
            throw InputError(doc.path, join_key(where, "values"), toml_text(arr), "a value is given twice");
    } else {
        throw InputError(doc.path, join_key(where, "kind"), kind, "must be continuous, integer or choice");
    }
    return v;
}

std::string resolved(const std::string& file, const std::string& rel) {
    const fs::path p(rel);
    return (p.is_absolute() ? p : fs::path(file).parent_path() / p).lexically_normal().string();
}

void load_constraints(const TomlDocument& doc, model::DesignSpec& s, const std::vector<std::string>& outcomes) {
    if (!has_key(doc.root, "constraints")) return;
    const toml::value& c = require_table(doc, doc.root, "", "constraints");
    for (const std::string& key : sorted_keys(c)) {
        if (key == "no_clogging") {
            const toml::value& v = toml::find(c, key);
            if (!v.is_boolean()) throw InputError(doc.path, "constraints.no_clogging", toml_text(v), "must be true or false");
            s.no_clogging = v.as_boolean();
            continue;
        }
        if (key == "tube_to_particle_diameter_min") {
            const double v = require_number(doc, c, "constraints", key);
            if (!(v >= 1.0 && v <= 100.0))
                throw InputError(doc.path, "constraints." + key, toml_text(toml::find(c, key)), "must lie in [1, 100]");
            s.min_tube_to_particle_diameter = v;
            continue;
        }
        const bool at_least = key.size() > 4 && key.compare(key.size() - 4, 4, "_min") == 0;
        const bool at_most = key.size() > 4 && key.compare(key.size() - 4, 4, "_max") == 0;
        const std::string outcome = (at_least || at_most) ? key.substr(0, key.size() - 4) : key;
        if (!(at_least || at_most) || std::find(outcomes.begin(), outcomes.end(), outcome) == outcomes.end())
            throw InputError(doc.path, "constraints." + key, toml_text(toml::find(c, key)),
                             "not a constraint (no_clogging, tube_to_particle_diameter_min, or OUTCOME_min / OUTCOME_max "
                             "with OUTCOME one of: " + names_of(outcomes) + ")");
        const double bound = require_number(doc, c, "constraints", key);
        if (!std::isfinite(bound)) throw InputError(doc.path, "constraints." + key, toml_text(toml::find(c, key)), "must be finite");
        s.constraints.push_back({outcome, at_least, bound});
    }
}

void load_objectives(const TomlDocument& doc, model::DesignSpec& s, const std::vector<std::string>& outcomes) {
    const toml::value& o = require_table(doc, doc.root, "", "objectives");
    reject_unknown_keys(doc, o, "objectives", {"maximise", "minimise"});
    for (const char* sense : {"maximise", "minimise"}) {
        if (!has_key(o, sense)) continue;
        const toml::value& arr = toml::find(o, sense);
        if (!arr.is_array()) throw InputError(doc.path, std::string("objectives.") + sense, toml_text(arr), "must be an array of outcome names");
        for (const toml::value& x : arr.as_array()) {
            const std::string name = x.is_string() ? x.as_string().str : toml_text(x);
            if (!x.is_string() || std::find(outcomes.begin(), outcomes.end(), name) == outcomes.end())
                throw InputError(doc.path, std::string("objectives.") + sense, name, "not an outcome (known: " + names_of(outcomes) + ")");
            s.objectives.push_back({name, std::string(sense) == "maximise"});
        }
    }
    if (s.objectives.empty() || s.objectives.size() > 2)
        throw InputError(doc.path, "objectives", fmt::format("{} objectives", s.objectives.size()), "give one or two objectives");
}

}  // namespace

model::DesignSpec load_design(const std::string& path, const std::vector<std::string>& outcomes) {
    const TomlDocument doc = parse_toml_file(path, "the design file");
    reject_unknown_keys(doc, doc.root, "", {"design", "variables", "constraints", "objectives"});
    model::DesignSpec s;
    s.source_file = path;
    const toml::value& d = require_table(doc, doc.root, "", "design");
    reject_unknown_keys(doc, d, "design", {"name", "sample", "inputs", "near_field", "seed", "points", "replicates",
                                           "confirmation_replicates"});
    s.name = require_string(doc, d, "design", "name");
    s.sample_case = resolved(path, require_string(doc, d, "design", "sample"));
    if (has_key(d, "inputs")) s.inputs_file = resolved(path, require_string(doc, d, "design", "inputs"));
    if (has_key(d, "near_field")) {
        const toml::value& v = toml::find(d, "near_field");
        if (!v.is_boolean()) throw InputError(doc.path, "design.near_field", toml_text(v), "must be true or false");
        s.near_field = v.as_boolean();
    }
    s.seed = static_cast<std::uint64_t>(whole_in(doc, d, "design", "seed", 0.0, 4294967295.0));
    // A response surface over k variables needs a few points per variable; 2000 points x 20
    // replicates bounds the runs a shared machine can do.
    s.points = static_cast<int>(whole_in(doc, d, "design", "points", 4.0, 2000.0));
    s.replicates = static_cast<int>(whole_in(doc, d, "design", "replicates", 1.0, 20.0));
    s.confirmation_replicates = static_cast<int>(whole_in(doc, d, "design", "confirmation_replicates", 2.0, 50.0));
    const toml::value& vars = require_table(doc, doc.root, "", "variables");
    for (const std::string& name : sorted_keys(vars)) s.variables.push_back(load_variable(doc, require_table(doc, vars, "variables", name), name));
    if (s.variables.empty()) throw InputError(doc.path, "variables", "", "give at least one design variable");
    if (s.points < static_cast<int>(2 * s.variables.size() + 2))
        throw InputError(doc.path, "design.points", std::to_string(s.points),
                         fmt::format("a surface over {} variables needs at least {} points", s.variables.size(), 2 * s.variables.size() + 2));
    load_constraints(doc, s, outcomes);
    load_objectives(doc, s, outcomes);
    return s;
}

}  // namespace tribo::input
