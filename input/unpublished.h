#pragma once
// The declared unpublished inputs (cases/unpublished.toml; model/unpublished.h) and how a case
// takes its values from them.
//
// Targets (where a value acts):
//   material.<M>.youngs_modulus_Pa              the materials file's Young's modulus of M
//   pair.<A>.<B>.restitution | .friction         the materials file's [[pair]] A-B (either order)
//   feed.rate_per_s                              the simulation's feed (the case's [feed])
//   feed.inlet_lateral_speed_m_s                 sd of the inlet's horizontal velocity components
//   charger.baffle_thickness_m | charger.collar_height_above_inlet_m | charger.tube_length_below_baffle_m
//   charging.wall_area_ratio                     dA_paper / dA_ours of wall contacts (Eq. 16)
//   charging.wall_area_factor.<M>                that ratio's factor for the species of material M
//   charging.pp_kappa                            a reading: paper or area_consistent kappa_c of PP contacts
//   feed.mode                                    a reading: plane (a stream), region (a fill released at once), holdup
//   contact.shear_dashpot                        a reading (choices), Eq. 9
//   contact.wall_curvature                       a reading: flat (r* = r) or curved walls (Eq. 3)
// A case names the file with [case] unpublished = "..." and may set any declared input by name
// in an [inputs] table (within its declared range). Every error names the file, the key and
// the value.
#include "input/material_library.h"
#include "model/dem_case.h"
#include "model/unpublished.h"

#include <map>
#include <optional>
#include <string>

namespace tribo::input {

model::DeclaredInputs load_declared_inputs(const std::string& path);

// Sets every declared input on the case (and records it in c.inputs): the [inputs] value if the
// case gives one (`given`, by name; `given_source` names where it was read), else the declared
// default, else the value already in the case or the materials file. `lib` is the case's
// materials file, for the defaults that live there and to check material and pair names.
void apply_declared_inputs(model::DemCase& c, const model::DeclaredInputs& decl, const MaterialLibrary& lib,
                           const std::map<std::string, double>& given, const std::string& given_source);

// The case's materials file with the case's declared material and pair inputs in force. Every
// run of a case loads its materials through this, never the file alone.
MaterialLibrary case_library(const model::DemCase& c);

// A declared input's value as written in run.toml and reports (a reading by its name).
std::string input_value_text(const model::DeclaredInput& d, double value);

// The value a case holds now at a numeric case target (feed, charger, charging), or none for a
// material, pair or reading target. A study may change a case after loading it (a feed-rate run):
// run.toml then records the value the run used.
std::optional<double> case_value(const model::DemCase& c, const std::string& target);

// Sets declared input `name` of an already resolved case to `value` (inside its range): the case
// field for a case target, the recorded value (read by case_library) for a material or pair one,
// the named choice for a reading (value: the choice's index, as load_input_overlay holds it).
// InputError naming `source` for an unknown name or a value outside the range.
void set_input(model::DemCase& c, const model::DeclaredInputs& decl, const std::string& name, double value,
               const std::string& source);

// A file of declared input values for every sample (tribo fit's calibrated_inputs.toml): an
// [inputs] table of values, and optional [ci95_low] / [ci95_high] tables with their 95% CIs
// (the unpublished-input uncertainty of the honest interval). Names must be declared, values
// inside their ranges and inside their CIs. A reading is given in [inputs] by the name of its
// choice (held as the choice's index) and has no CI.
struct InputOverlay {
    std::string path;
    std::map<std::string, double> values, ci95_low, ci95_high;
};
InputOverlay load_input_overlay(const std::string& path, const model::DeclaredInputs& decl);

// The declaration of `name`, or nullptr.
const model::DeclaredInput* find_input(const model::DeclaredInputs& decl, const std::string& name);

}  // namespace tribo::input
