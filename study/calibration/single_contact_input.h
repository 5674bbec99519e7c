#pragma once
// A user's file of measured single-contact charge transfers (`tribo calibrate --single-contact`;
// format in docs/formats.md), read and validated once. One row per measurement series:
//   PW: a particle (material, radius) dropped from rest onto a plate (partner_material) inclined at angle_deg;
//   PP: an impactor (partner_material, partner_radius) dropped onto a target (material, radius), the line
//       of centres at angle_deg from the vertical; the target's charge is the one measured (particle i).
// Every refusal is an InputError naming the file, "row R (line L), COLUMN" and the value.
#include <optional>
#include <string>
#include <vector>

namespace tribo::input { class MaterialLibrary; }

namespace tribo::study {

struct SingleContactRow {
    std::size_t row = 0;           // data row, from 1
    std::string file, where;       // the file, and "row R (line L)" for errors found later
    std::string key(const std::string& column) const { return where + ", " + column; }
    bool wall = true;              // PW, else PP
    std::string material;          // the measured particle (PW: dropped; PP: target)
    double radius_m = 0.0;
    std::string partner_material;  // PW: the plate; PP: the impactor
    double partner_radius_m = 0.0; // PP only
    double drop_height_m = 0.0;
    double angle_deg = 0.0;
    double q_initial_C = 0.0;                   // q_i before the contact
    double partner_q_initial_C = 0.0;           // PP: q_j before the contact
    std::optional<double> q_sat_C;              // q_i,sat against the partner's material; unset: from Eq. 15
    std::optional<double> q_sat_ci95_C;         // its 95% CI half-width (PW: gives gamma_pw's range)
    std::optional<double> partner_q_sat_C;      // PP: q_j,sat against the measured particle's material
    double dq_mean_C = 0.0, dq_ci95_C = 0.0;    // change of the measured particle's charge, mean and 95% CI half-width
    // Same material and radius: Eqs. 18-19 instead of 17.
    bool similar() const;
};

std::vector<SingleContactRow> load_single_contact(const std::string& path, const input::MaterialLibrary& lib);

}  // namespace tribo::study
