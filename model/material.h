#pragma once
// Elastic properties of one material. SI units.
#include <cmath>
#include <limits>
#include <string>

namespace tribo::model {

struct Material {
    std::string name;
    double youngs_modulus_Pa = 0.0;  // Y; +infinity for an ideally rigid body
    double poisson_ratio = 0.0;      // nu, -1 < nu < 0.5
    double density_kg_m3 = 0.0;      // rho

    bool rigid() const { return std::isinf(youngs_modulus_Pa); }
    // Isotropic elasticity: G = Y / (2 (1 + nu)).
    double shear_modulus_Pa() const { return youngs_modulus_Pa / (2.0 * (1.0 + poisson_ratio)); }
};

inline Material rigid_material(std::string name = "rigid") {
    return Material{std::move(name), std::numeric_limits<double>::infinity(), 0.0,
                    std::numeric_limits<double>::infinity()};
}

}  // namespace tribo::model
