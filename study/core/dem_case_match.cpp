#include "study/core/dem_case_match.h"

#include "input/dem_case.h"
#include "input/unpublished.h"
#include "model/input_error.h"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace tribo::study {

namespace {

// One field of a resolved case (input::resolved_toml): "section.key" (species numbered:
// "species.0.name"), its value as written, and for an [inputs] line the source after ": ".
struct Field {
    std::string value, source;
};
using Fields = std::map<std::string, Field>;

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The '#' that starts a comment: outside a quoted string.
std::size_t comment_start(const std::string& line) {
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] == '"' && (i == 0 || line[i - 1] != '\\')) quoted = !quoted;
        if (line[i] == '#' && !quoted) return i;
    }
    return std::string::npos;
}

Fields fields_of(const std::string& text) {
    Fields out;
    std::istringstream in(text);
    std::string line, section;
    std::map<std::string, int> arrays;  // [[name]] seen so far
    while (std::getline(in, line)) {
        const std::size_t hash = comment_start(line);
        const std::string comment = hash == std::string::npos ? "" : line.substr(hash + 1);
        const std::string body = trim(hash == std::string::npos ? line : line.substr(0, hash));
        if (body.empty()) continue;
        if (body.rfind("[[", 0) == 0) {
            const std::string name = trim(body.substr(2, body.size() - 4));
            section = fmt::format("{}.{}", name, arrays[name]++);
            continue;
        }
        if (body.front() == '[') {
            section = trim(body.substr(1, body.size() - 2));
            continue;
        }
        const std::size_t eq = body.find('=');
        if (eq == std::string::npos) continue;
        std::string key = trim(body.substr(0, eq));
        if (key.size() >= 2 && key.front() == '"') key = key.substr(1, key.size() - 2);
        const std::size_t colon = comment.rfind(": ");
        out[section + "." + key] = {trim(body.substr(eq + 1)), colon == std::string::npos ? "" : trim(comment.substr(colon + 2))};
    }
    return out;
}

// Fields that may differ: where files were read from (their values are compared through the
// resolved inputs), and the charging the surrogate does itself.
const std::set<std::string> kExempt = {"case.source_file",         "case.materials",          "case.unpublished",
                                       "charging.species_parameters", "charging.pair_parameters", "charging.channels",
                                       "charging.near_field",      "charging.near_field_cutoff_mm", "charging.baffle_images",
                                       "charging.tube_images"};

// Sources of a resolved input that are the case's own, not a study's or an inputs file's.
const std::set<std::string> kOwnSources = {"case file", "materials file", "declared default"};

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "dem", path, "the DEM folder has no resolved case (case.toml): is it a DEM result folder?");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

model::DemCase case_of_dem_run(const model::DemCase& c, const std::string& dem_dir) {
    const std::string file = dem_dir + "/case.toml";
    const Fields dem = fields_of(read_text(file));
    model::DemCase out = c;
    std::vector<std::pair<std::string, std::string>> applied;  // declared input name, value text
    for (const auto& [key, f] : dem)
        if (key.rfind("inputs.", 0) == 0 && !kOwnSources.count(f.source)) applied.push_back({key.substr(7), f.value});
    if (!applied.empty()) {
        if (out.unpublished_path.empty())
            throw InputError(file, "inputs." + applied.front().first, applied.front().second,
                             "the DEM run set this declared input, but the case " + c.path + " declares no unpublished inputs");
        const model::DeclaredInputs decl = input::load_declared_inputs(out.unpublished_path);
        for (const auto& [name, text] : applied) {
            const model::DeclaredInput* d = input::find_input(decl, name);
            if (!d) throw InputError(file, "inputs." + name, text, "not a declared input of " + decl.path);
            double v = 0.0;
            if (d->categorical()) {
                const std::string choice = text.size() >= 2 && text.front() == '"' ? text.substr(1, text.size() - 2) : text;
                std::size_t k = 0;
                while (k < d->choices.size() && d->choices[k] != choice) ++k;
                if (k == d->choices.size()) throw InputError(file, "inputs." + name, text, "is not one of the declared choices");
                v = static_cast<double>(k);
            } else {
                char* end = nullptr;
                v = std::strtod(text.c_str(), &end);
                if (text.empty() || *end != '\0') throw InputError(file, "inputs." + name, text, "expected a number");
            }
            input::set_input(out, decl, name, v, file);
        }
        input::validate(out, input::case_library(out));
    }
    const Fields ours = fields_of(input::resolved_toml(out));
    model::DemCase defaults;  // every field at its default, the optional [charging] section too
    defaults.charging.enabled = c.charging.enabled;
    const Fields default_fields = fields_of(input::resolved_toml(defaults));
    std::set<std::string> keys;
    for (const auto& [k, f] : dem) keys.insert(k);
    for (const auto& [k, f] : ours) keys.insert(k);
    for (const std::string& k : keys) {
        if (kExempt.count(k)) continue;
        const auto a = dem.find(k), b = ours.find(k);
        // A case.toml written before a field existed ran with that field's default: a field the
        // DEM's file lacks counts as a difference only where the case sets it away from its
        // default (a model::DemCase's own, or a declared input's).
        // An [inputs] line only records a value; where it acts (feed.mode, charger.*, charging.*)
        // is compared in its own section, so an input the older file did not record is skipped.
        if (a == dem.end() && k.rfind("inputs.", 0) == 0) continue;
        if (a == dem.end() && b != ours.end()) {
            const auto d = default_fields.find(k);
            if ((d != default_fields.end() && d->second.value == b->second.value) || b->second.source == "declared default")
                continue;
        }
        const std::string dv = a == dem.end() ? "(absent)" : a->second.value, cv = b == ours.end() ? "(absent)" : b->second.value;
        if (dv != cv)
            throw InputError(file, k, dv,
                             fmt::format("the DEM run is of another case: {} has {} = {}; give the case the run was made "
                                         "from (only the charging tables may differ)",
                                         c.path, k, cv));
    }
    return out;
}

}  // namespace tribo::study
