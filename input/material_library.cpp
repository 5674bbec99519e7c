#include "input/material_library.h"

#include "input/toml_access.h"

#include <cmath>
#include <fmt/format.h>

namespace tribo::input {

namespace {
std::string num(double v) { return fmt::format("{}", v); }
}  // namespace

// Validity limits: from soft gels (1e5 Pa) to beyond diamond (1.2e12 Pa); outside them Hertz
// contact times and the default time step leave what CVODE and the DEM can resolve.
void check_youngs_modulus(double v, const std::string& source, const std::string& key) {
    if (!(std::isinf(v) && v > 0) && !(v >= 1e5 && v <= 1e13))
        throw InputError(source, key, num(v), "Young's modulus must lie in [1e5, 1e13] Pa (inf for a rigid body)");
}
void check_poisson_ratio(double v, const std::string& source, const std::string& key) {
    if (!(v > -1.0 && v < 0.5)) throw InputError(source, key, num(v), "Poisson ratio must lie in (-1, 0.5)");
}
// From aerogels (about 10 kg/m^3) to above osmium (22 590 kg/m^3).
void check_density(double v, const std::string& source, const std::string& key) {
    if (!(v >= 10.0 && v <= 1e5)) throw InputError(source, key, num(v), "density must lie in [10, 1e5] kg/m^3");
}
// Coulomb coefficients of dry solids stay below about 2; 10 leaves room and excludes nonsense.
void check_friction(double v, const std::string& source, const std::string& key) {
    if (!(v >= 0.0 && v <= 10.0)) throw InputError(source, key, num(v), "friction coefficient must lie in [0, 10]");
}
// Eq. 7's damping ratio goes through ln(e): e = 0 is undefined; below 0.01 the contact is
// overdamped beyond anything a granular material shows.
void check_restitution(double v, const std::string& source, const std::string& key) {
    if (!(v >= 0.01 && v <= 1.0)) throw InputError(source, key, num(v), "restitution must lie in [0.01, 1]");
}

MaterialLibrary MaterialLibrary::load(const std::string& path) {
    const TomlDocument doc = parse_toml_file(path);
    MaterialLibrary lib;
    lib.path_ = path;
    reject_unknown_keys(doc, doc.root, "", {"material", "pair"});

    const toml::value& mats = require_table(doc, doc.root, "", "material");
    for (const std::string& name : sorted_keys(mats)) {
        const std::string where = "material." + name;
        const toml::value& t = require_table(doc, mats, "material", name);
        reject_unknown_keys(doc, t, where, {"youngs_modulus_Pa", "poisson_ratio", "density_kg_m3", "friction", "source"});
        model::Material m;
        m.name = name;
        m.youngs_modulus_Pa = require_number(doc, t, where, "youngs_modulus_Pa");
        check_youngs_modulus(m.youngs_modulus_Pa, path, where + ".youngs_modulus_Pa");
        m.poisson_ratio = require_number(doc, t, where, "poisson_ratio");
        check_poisson_ratio(m.poisson_ratio, path, where + ".poisson_ratio");
        m.density_kg_m3 = require_number(doc, t, where, "density_kg_m3");
        check_density(m.density_kg_m3, path, where + ".density_kg_m3");
        if (has_key(t, "friction")) {
            const double mu = require_number(doc, t, where, "friction");
            check_friction(mu, path, where + ".friction");
            lib.material_friction_[name] = mu;
        }
        if (has_key(t, "source")) require_string(doc, t, where, "source");
        lib.materials_[name] = m;
    }

    if (has_key(doc.root, "pair")) {
        const toml::value& pairs = doc.root.at("pair");
        if (!pairs.is_array()) throw InputError(path, "pair", toml_text(pairs), "must be an array of tables ([[pair]])");
        const auto& arr = pairs.as_array();
        for (std::size_t idx = 0; idx < arr.size(); ++idx) {
            const std::string where = fmt::format("pair[{}]", idx);
            const toml::value& t = arr[idx];
            if (!t.is_table()) throw InputError(path, where, toml_text(t), "must be a table");
            reject_unknown_keys(doc, t, where, {"materials", "friction", "restitution", "source"});
            if (!has_key(t, "materials") || !t.at("materials").is_array() || t.at("materials").as_array().size() != 2)
                throw InputError(path, where + ".materials", has_key(t, "materials") ? toml_text(t.at("materials")) : "",
                                 "must list exactly two material names");
            std::string names[2];
            for (int s = 0; s < 2; ++s) {
                const toml::value& nv = t.at("materials").as_array()[s];
                if (!nv.is_string()) throw InputError(path, where + ".materials", toml_text(nv), "is not a material name");
                names[s] = nv.as_string().str;
                if (!lib.has_material(names[s]))
                    throw InputError(path, where + ".materials", names[s], "unknown material (not in [material])");
            }
            PairEntry entry;
            if (has_key(t, "friction")) {
                entry.friction = require_number(doc, t, where, "friction");
                check_friction(*entry.friction, path, where + ".friction");
            }
            entry.restitution = require_number(doc, t, where, "restitution");
            check_restitution(*entry.restitution, path, where + ".restitution");
            if (has_key(t, "source")) require_string(doc, t, where, "source");
            const auto key = ordered(names[0], names[1]);
            if (lib.pairs_.count(key))
                throw InputError(path, where + ".materials", names[0] + "-" + names[1], "pair given twice");
            lib.pairs_[key] = entry;
        }
    }
    return lib;
}

const model::Material& MaterialLibrary::material(const std::string& name) const {
    auto it = materials_.find(name);
    if (it == materials_.end()) {
        std::string list;
        for (const auto& [k, v] : materials_) list += (list.empty() ? "" : ", ") + k;
        throw InputError(path_, "material", name, "unknown material (known: " + list + ")");
    }
    return it->second;
}

PairProperties MaterialLibrary::pair(const std::string& a, const std::string& b) const {
    material(a);
    material(b);
    auto it = pairs_.find(ordered(a, b));
    if (it == pairs_.end() || !it->second.restitution)
        throw InputError(path_, "pair", a + "-" + b, "no [[pair]] entry with a restitution for these materials");
    PairProperties p;
    p.restitution = *it->second.restitution;
    if (it->second.friction) {
        p.friction = *it->second.friction;
    } else {
        auto fa = material_friction_.find(a), fb = material_friction_.find(b);
        if (fa == material_friction_.end() || fb == material_friction_.end())
            throw InputError(path_, "pair", a + "-" + b,
                             "no friction for this pair, and not both materials give one for the min rule");
        p.friction = std::min(fa->second, fb->second);  // paper, Eq. 5: the minimum coefficient of friction
    }
    return p;
}

void MaterialLibrary::set_youngs_modulus(const std::string& name, double value, const std::string& source,
                                         const std::string& key) {
    material(name);
    check_youngs_modulus(value, source, key);
    materials_[name].youngs_modulus_Pa = value;
}

void MaterialLibrary::set_pair_friction(const std::string& a, const std::string& b, double value, const std::string& source,
                                        const std::string& key) {
    pair(a, b);  // the pair exists, with a restitution
    check_friction(value, source, key);
    pairs_[ordered(a, b)].friction = value;
}

void MaterialLibrary::set_pair_restitution(const std::string& a, const std::string& b, double value,
                                           const std::string& source, const std::string& key) {
    pair(a, b);
    check_restitution(value, source, key);
    pairs_[ordered(a, b)].restitution = value;
}

}  // namespace tribo::input
