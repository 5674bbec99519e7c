#pragma once
// The materials file (cases/materials.toml): elastic properties per material and contact
// properties (friction, restitution) per pair of materials. Validated once, at load.
#include "model/material.h"

#include <map>
#include <optional>
#include <string>
#include <utility>

namespace tribo::input {

struct PairProperties {
    double friction = 0.0;     // Coulomb coefficient mu of Eq. 5 [-]
    double restitution = 1.0;  // normal coefficient of restitution e, 0 < e <= 1 [-]
};

class MaterialLibrary {
public:
    // Throws InputError naming the file, the key and the value for anything malformed.
    static MaterialLibrary load(const std::string& path);

    const model::Material& material(const std::string& name) const;  // throws InputError if unknown
    bool has_material(const std::string& name) const { return materials_.count(name) != 0; }
    // Friction and restitution of a pair (either order). Friction falls back to the paper's rule
    // mu = min(mu_i, mu_j) when the pair gives none and both materials give one; a pair without
    // restitution, or without any friction, is an error, never a silent mixing rule.
    PairProperties pair(const std::string& a, const std::string& b) const;
    const std::string& path() const { return path_; }
    std::map<std::string, model::Material> const& materials() const { return materials_; }

    // A value set in code (a declared unpublished input in force: input/unpublished.h), checked
    // as the file's value would be; `source` and `key` name where it came from for errors.
    void set_youngs_modulus(const std::string& name, double value, const std::string& source, const std::string& key);
    void set_pair_friction(const std::string& a, const std::string& b, double value, const std::string& source,
                           const std::string& key);
    void set_pair_restitution(const std::string& a, const std::string& b, double value, const std::string& source,
                              const std::string& key);

private:
    struct PairEntry {
        std::optional<double> friction;
        std::optional<double> restitution;
    };
    static std::pair<std::string, std::string> ordered(const std::string& a, const std::string& b) {
        return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
    }
    std::string path_;
    std::map<std::string, model::Material> materials_;
    std::map<std::string, double> material_friction_;
    std::map<std::pair<std::string, std::string>, PairEntry> pairs_;
};

// Checks of single values shared by the file loader and the command line.
void check_youngs_modulus(double value, const std::string& source, const std::string& key);
void check_poisson_ratio(double value, const std::string& source, const std::string& key);
void check_density(double value, const std::string& source, const std::string& key);
void check_friction(double value, const std::string& source, const std::string& key);
void check_restitution(double value, const std::string& source, const std::string& key);

}  // namespace tribo::input
