#pragma once
// From a case to the things an Engine needs: species, pair tables (Eqs. 3, 4, 8, 10 per pair of
// species and per species on the wall) and the charger's walls. The time step is chosen by the
// caller (verify/time_step.h) and handed to the run: the DEM never calls its oracle.
#include "cases/material_library.h"
#include "model/dem_case.h"
#include "dem/engine/engine.h"

#include <string>

namespace tribo::run {

struct ChargerModel {
    std::vector<model::Species> species;
    std::vector<model::Material> species_material;  // [si]
    std::vector<contact::PairParameters> pair_table;  // [si * n + sj]
    std::vector<contact::PairParameters> wall_table;  // [si]; [c * n + si] with curved walls (engine.h)
    engine::WallSet walls;
    double tube_radius = 0.0;
    double z_inlet = 0.0;   // insertion height of the centres [m]
    double z_exit = 0.0;    // a particle has left once z + r < z_exit (the tube's open bottom) [m]
    double z_top = 0.0;     // top of the collar [m] (raised for a region feed that needs it, insertion.h)
};

ChargerModel build_charger(const model::DemCase& c, const cases::MaterialLibrary& lib);

}  // namespace tribo::run
