#pragma once
// The paper's single-contact apparatus (Sections 4.1.2, 4.1.3) as collisions, and the kappa_c
// cross-check: kappa_c from Eqs. 16-18 is inversely proportional to dA, and Eq. 19 gives
// kappa_c = 4 pi r^2 / dA for neutral similar particles.
#include "dem/contact/options.h"
#include "model/material.h"
#include "verify/verlet_collision.h"

#include <string>
#include <vector>

namespace tribo::input { class MaterialLibrary; }

namespace tribo::verify {

struct ApparatusSettings {
    double pw_drop_height_m = 0.125;       // Section 4.1.2 (published)
    double pw_plate_angle_deg = 45.0;      // Section 4.1.2 (published)
    double pp_drop_height_m = 0.125;       // not published: the PW height, documented default
    double pp_impact_angle_deg = 45.0;     // not published: documented default (angle of the line of centres from vertical)
    double impactor_radius_m = 4.76e-3;    // Section 4.1.3
    double target_radius_m = 3.18e-3;      // Section 4.1.3
    std::vector<double> pw_radii_m{3.18e-3, 4.76e-3};
    double gravity_m_s2 = 9.81;
    double dt_s = 0.0;                     // stepper dt; 0: the largest safe dt of each collision (1% rule)
    contact::ContactOptions options;
    contact::DashpotVelocity dashpot_velocity = contact::DashpotVelocity::full_step_estimate;
};

struct ApparatusRow {
    std::string contact;   // "PW" or "PP"
    std::string material;
    double radius_m;       // the particle whose charge is measured (PW: the dropped one; PP: the target)
    double partner_radius_m;  // 0 for the wall
    double normal_speed_m_s, tangential_speed_m_s;
    double dt_s;
    double max_overlap_m;
    double delta_area_cvode_m2, delta_area_stepper_m2;
    double kappa_ratio_stepper_over_cvode;  // kappa_c(stepper dA) / kappa_c(CVODE dA) = dA_cvode / dA_stepper
    double kappa_eq19_cvode, kappa_eq19_stepper;  // 4 pi r^2 / dA
};

// One single-contact measurement's apparatus, as a row of a user's file gives it (SI units).
// PW: a particle dropped from rest onto a plate inclined at plate_angle_deg (= the angle of incidence
// from the plate's normal). PP: an impactor dropped from rest onto a free target, the line of
// centres at impact_angle_deg from the vertical.
struct WallDrop {
    std::string material, wall_material;
    double radius_m = 0.0, drop_height_m = 0.0, plate_angle_deg = 45.0;
};
struct ParticleImpact {
    std::string impactor_material, target_material;
    double impactor_radius_m = 0.0, target_radius_m = 0.0, drop_height_m = 0.0, impact_angle_deg = 45.0;
};
// The collisions (gravity, options and dashpot velocity from the settings; materials from the library,
// which throws InputError for an unknown one).
StepperCollisionInput wall_drop_collision(const input::MaterialLibrary& lib, const WallDrop& d, const ApparatusSettings& s);
StepperCollisionInput particle_impact_collision(const input::MaterialLibrary& lib, const ParticleImpact& d,
                                                const ApparatusSettings& s);

// The contact area swept by one collision: pi r* delta_max by CVODE, and the DEM stepper's sum of
// dA = max(0, A(t+dt) - A(t)) at s.dt_s (0: the largest safe dt, 1% rule) when with_stepper.
struct ContactAreas {
    double cvode_m2 = 0.0;
    double stepper_m2 = 0.0;  // 0 without the stepper
    double dt_s = 0.0;        // the stepper's dt; 0 without the stepper
};
ContactAreas contact_areas(const StepperCollisionInput& c, const ApparatusSettings& s, bool with_stepper = true);

// One row per material and size: PW drops onto the 45 degree plate; PP impactor onto target.
std::vector<ApparatusRow> apparatus_table(const input::MaterialLibrary& lib, const std::vector<std::string>& materials,
                                          const ApparatusSettings& s);

// Table 3 of the paper gives kappa_c,PP per species; through Eq. 19 it implies dA = 4 pi r^2 / kappa.
struct Table3Row {
    std::string material;
    double radius_m;
    double kappa_pp_min, kappa_pp_avg, kappa_pp_max;
    double implied_delta_area_avg_m2;      // 4 pi r^2 / kappa_avg
    double implied_delta_area_range_m2[2]; // from kappa_max and kappa_min
    double computed_delta_area_m2;         // same-species collision at the apparatus impact (CVODE)
    double ratio_computed_over_implied;
};
std::vector<Table3Row> table3_comparison(const input::MaterialLibrary& lib, const std::string& species_params_csv,
                                         const ApparatusSettings& s);

}  // namespace tribo::verify
