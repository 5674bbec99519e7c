#pragma once
// Turns command-line choices (materials by name or inline, radii in mm, speeds, angles) into a
// validated single-collision input for verify/. Errors name the option and the bad value.
#include "input/material_library.h"
#include "verify/verlet_collision.h"

#include <array>
#include <map>
#include <optional>
#include <string>

namespace tribo::study {

struct CollisionChoice {
    std::string particle = "PTFE";  // material name, or inline "Y=5e8,nu=0.46,rho=2200"
    std::string particle_option = "--particle";  // the option that named `particle`, for messages
    double radius_mm = 1.59;
    std::string wall = "Aluminium"; // material name, "rigid", or inline; used when partner is empty
    std::string partner;            // a second sphere's material (particle-particle)
    double partner_radius_mm = 0.0; // 0: same as radius
    std::optional<double> restitution, friction;
    // The relative centre velocity at first touch, one of three ways (normal +z from the partner
    // or wall to the particle, tangent +x):
    double speed_m_s = 1.0;         // (a) impact speed (magnitude of the relative centre velocity)
    double angle_deg = 0.0;         //     and incidence angle from the normal
    std::optional<double> normal_speed_m_s;      // (b) approach speed along the normal ...
    double tangential_speed_m_s = 0.0;           //     ... and tangential speed
    std::optional<std::array<double, 2>> particle_velocity_m_s;  // (c) per-body velocities (x, z)
    std::optional<std::array<double, 2>> partner_velocity_m_s;   //     (partner: a sphere only)
    double spin_rad_s = 0.0;          // initial spins about +y; +spin moves the contact point along -x
    double partner_spin_rad_s = 0.0;
    std::map<std::string, std::string> text;  // the user's text of each given option, for messages
    std::string shear_dashpot = "sticking";
    std::string dashpot_velocity = "full-step";
    bool no_tension = false;
};

// A material from the library, "rigid", or inline "Y=...,nu=...,rho=..." (SI units).
model::Material resolve_material(const input::MaterialLibrary& lib, const std::string& spec, const std::string& option);

verify::StepperCollisionInput make_collision(const input::MaterialLibrary& lib, const CollisionChoice& c);

contact::ContactOptions contact_options(const CollisionChoice& c);
contact::DashpotVelocity dashpot_velocity(const std::string& value, const std::string& option);

// Human-readable one-line description of the collision.
std::string describe(const CollisionChoice& c);

void require_positive(double value, const std::string& option);

// The user's text of `option` in `text` (the options given), else `value` as a number: messages
// show a value as it was typed, never as it was converted.
std::string as_given(const std::map<std::string, std::string>& text, const std::string& option, double value);

// A sphere of a single collision: from 0.01 mm (below it adhesion and air drag, which the model
// leaves out, outweigh gravity and the contact forces; the DEM's cases refuse such particles
// too) to 1000 mm (a boulder, not a particle). Radii in mm.
constexpr double min_radius_mm = 0.01, max_radius_mm = 1000.0;
void check_radius_mm(double value, const std::string& option, const std::string& text);

// A stepper time step for collision c, against verify/validity.h's bounds (InputError on
// `option`, showing `text`, or dt if text is empty).
void check_time_step(const verify::StepperCollisionInput& c, double dt, const std::string& option,
                     const std::string& text = "");

// Runs f; a CVODE failure inside becomes an InputError that names the collision's inputs.
template <class F> auto naming_inputs(const CollisionChoice& c, F&& f) -> decltype(f());
void rethrow_cvode_failure(const CollisionChoice& c);  // inside a catch block

template <class F> auto naming_inputs(const CollisionChoice& c, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (...) {
        rethrow_cvode_failure(c);
        throw;
    }
}

}  // namespace tribo::study
