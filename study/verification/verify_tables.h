#pragma once
// The tables that `tribo verify ...` prints and `tribo paper` puts in its report: each is built
// once, as text for the terminal and Markdown, and as CSV with units in the column names.
#include "io/table.h"
#include "study/verification/collision_setup.h"
#include "verify/apparatus.h"

#include <map>
#include <string>
#include <vector>

namespace tribo::study {

io::Table pair_parameters_table(const verify::StepperCollisionInput& c);
// dt <= 0: the largest safe dt of this collision.
io::Table normal_table(const verify::StepperCollisionInput& c, double dt);
io::Table oblique_table(const verify::StepperCollisionInput& c, double dt);
io::Table convergence_table(const verify::StepperCollisionInput& c, double dt0, int levels, double phase);

struct TimestepSettings {
    double radius_m = 0.794e-3;  // the smallest particle of the paper's samples
    double speed_m_s = 2.0;      // bound on impact speeds in the charger (see docs)
    double tolerance = 0.01;
    std::vector<std::string> materials{"PTFE", "PA66", "PVC"};
    std::map<std::string, std::string> text;  // the user's text of the options given, for messages
};
io::Table timestep_table(const input::MaterialLibrary& lib, const TimestepSettings& s);

io::Table apparatus_rows_table(const input::MaterialLibrary& lib, const std::vector<std::string>& materials,
                           const verify::ApparatusSettings& s);
io::Table table3_table(const input::MaterialLibrary& lib, const std::string& species_params_csv,
                   const verify::ApparatusSettings& s);

}  // namespace tribo::study
