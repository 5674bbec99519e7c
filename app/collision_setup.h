#pragma once
// Turns command-line choices (materials by name or inline, radii in mm, speeds, angles) into a
// validated single-collision input for verify/. Errors name the option and the bad value.
#include "cases/material_library.h"
#include "verify/verlet_collision.h"

#include <optional>
#include <string>

namespace tribo::app {

struct CollisionChoice {
    std::string particle = "PTFE";  // material name, or inline "Y=5e8,nu=0.46,rho=2200"
    double radius_mm = 1.59;
    std::string wall = "Aluminium"; // material name, "rigid", or inline; used when partner is empty
    std::string partner;            // a second sphere's material (particle-particle)
    double partner_radius_mm = 0.0; // 0: same as radius
    std::optional<double> restitution, friction;
    double speed_m_s = 1.0;         // impact speed (magnitude of the relative centre velocity)
    double angle_deg = 0.0;         // incidence angle from the normal
    std::string shear_dashpot = "sticking";
    std::string dashpot_velocity = "full-step";
    bool no_tension = false;
};

// A material from the library, "rigid", or inline "Y=...,nu=...,rho=..." (SI units).
contact::Material resolve_material(const cases::MaterialLibrary& lib, const std::string& spec, const std::string& option);

verify::StepperCollisionInput make_collision(const cases::MaterialLibrary& lib, const CollisionChoice& c);

contact::ContactOptions contact_options(const CollisionChoice& c);
contact::DashpotVelocity dashpot_velocity(const std::string& value, const std::string& option);

// Human-readable one-line description of the collision.
std::string describe(const CollisionChoice& c);

void require_positive(double value, const std::string& option);

}  // namespace tribo::app
