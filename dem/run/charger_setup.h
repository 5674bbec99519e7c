#pragma once
// From a case to the things an Engine needs: species, pair tables (Eqs. 3, 4, 8, 10 per pair of
// species and per species on the wall), the charger's walls, and the default time step.
#include "cases/dem_case.h"
#include "dem/engine/engine.h"

#include <string>

namespace tribo::run {

struct ChargerModel {
    std::vector<engine::Species> species;
    std::vector<contact::Material> species_material;  // [si]
    std::vector<contact::PairParameters> pair_table;  // [si * n + sj]
    std::vector<contact::PairParameters> wall_table;  // [si]
    engine::WallSet walls;
    double tube_radius = 0.0;
    double z_inlet = 0.0;   // insertion height of the centres [m]
    double z_exit = 0.0;    // a particle has left once z + r < z_exit (the tube's open bottom) [m]
    double z_top = 0.0;     // top of the collar [m]
};

ChargerModel build_charger(const cases::DemCase& c, const cases::MaterialLibrary& lib);

struct TimeStepChoice {
    double dt_s = 0.0;
    double rayleigh_limit_s = 0.0;  // 0.2 T_Rayleigh of the smallest, softest species
    double contact_limit_s = 0.0;   // largest dt keeping dA within 1% for every pair (verify/)
    std::string binding;            // which limit binds, and for which pair
};
// The default: the smaller of the two limits, rounded down to 4 significant digits. The contact
// limit uses the DEM's contact options. The limits come from CVODE (contact time and dA of the
// oracle), and a DEM run depends on every bit of its dt: rounding keeps a change in the oracle's
// last bits (a better-conditioned CVODE state, another SUNDIALS) out of the DEM's records, and
// rounding down keeps the rule a bound (at most 0.1% below it).
// x rounded towards zero to `digits` significant decimal digits (x > 0 and finite; else x).
double round_down_significant(double x, int digits);
TimeStepChoice default_time_step(const ChargerModel& m, double impact_speed_bound, const contact::ContactOptions& options,
                                 contact::DashpotVelocity dashpot_velocity);

}  // namespace tribo::run
